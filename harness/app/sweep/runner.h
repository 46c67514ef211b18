#pragma once
// `shadebench run`: checks every option and scene file, then measures the sweep into a run folder, in
// this process or in --processes fresh processes in turn (processes.h), each of which sets up (or
// restores) every case and measures its rounds.
#include <string>

#include "harness/app/sweep/config.h"

namespace shadebench {

// The exit status: 0 every case ok or skipped, 1 a case failed or rendered NaN/Inf. Throws InputError or
// ContextError (exit 2) before anything is written.
int run_sweep(const SweepConfig& config);

// One process of a run (config.only_process, or 1): creates the run folder (process 1) or continues it.
int run_process(const SweepConfig& config, uint32_t process);

}  // namespace shadebench
