#pragma once
// `shadebench compare BASELINE_DIR NEW_DIR`: a CI gate on timings and quality (exit 1 on regression).
#include <string>
#include <vector>

namespace shadebench {
int run_compare(const std::vector<std::string>& args);  // throws InputError
std::string compare_usage();
}  // namespace shadebench
