#pragma once
// `shadebench run`: validates everything, then measures every case in interleaved rounds and writes
// the run folder (design.md, Output).
#include <string>

#include "harness/cli/run_options.h"

namespace shadebench {
// Returns the exit status: 0 all cases ok or skipped, 1 a case failed or showed NaN/Inf pixels.
// Throws InputError or ContextError (exit 2) before anything is written.
// With options.processes > 1 (and no --stop-after-round), the rounds run in that many processes
// (process_split.h).
int run_sweep(const RunOptions& options);

// results/<UTC time>-<random id>: a new run folder's default name.
std::string default_run_dir();
}  // namespace shadebench
