#pragma once
// `shadebench ab A_BINARY B_BINARY [run options]`: two builds measured in alternating fresh processes
// into one run folder each, then compared as pairs (docs/ci.md, The gate).
#include <string>
#include <vector>

namespace shadebench {
std::string ab_usage();
int run_ab(const std::vector<std::string>& args);
}  // namespace shadebench
