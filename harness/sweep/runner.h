#pragma once
// `shadebench run`: validates everything, then measures every case in interleaved rounds and writes
// the run folder (design.md, Output).
#include "harness/cli/run_options.h"

namespace shadebench {
// Returns the exit status: 0 all cases ok or skipped, 1 a case failed or showed NaN/Inf pixels.
// Throws InputError or ContextError (exit 2) before anything is written.
int run_sweep(const RunOptions& options);
}  // namespace shadebench
