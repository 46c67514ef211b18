#pragma once
// `shadebench check RUN_DIR`: the run folder read as compare, merge and --resume read it, so that a
// reader in another language (the report scripts) takes a folder only once the harness has.
#include <string>
#include <vector>

namespace shadebench {
std::string check_usage();
int run_check(const std::vector<std::string>& args);  // throws InputError
}  // namespace shadebench
