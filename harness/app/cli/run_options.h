#pragma once
// `shadebench run`'s command line: a preset's values, overridden by explicit options, into the sweep's
// configuration. Everything is checked here or in plan_sweep, before anything is written.
#include <string>
#include <vector>

#include "harness/app/sweep/config.h"

namespace shadebench {

// Parses the arguments after "run". Throws InputError naming the option and the value.
SweepConfig parse_run_options(const std::vector<std::string>& args);
std::string run_usage();

}  // namespace shadebench
