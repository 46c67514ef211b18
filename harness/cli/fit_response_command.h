#pragma once
// `shadebench fit-response OUT.json RUN_DIR...`: each case's exponent on the dense calibration, fitted
// over stored runs of one build (response.h), for `compare --response`.
#include <string>
#include <vector>

namespace shadebench {
int run_fit_response(const std::vector<std::string>& args);  // throws InputError
std::string fit_response_usage();
}  // namespace shadebench
