#pragma once
// `shadebench stress`: renders every stress setting through every variant that applies and scores it
// against the variant's own model in double precision (docs/robustness.md). Exit 0 when no gated case
// has a NaN or Inf pixel or exceeds its bound, 1 otherwise, 2 on bad input.
#include <string>
#include <vector>

namespace shadebench {
int run_stress(const std::vector<std::string>& args);  // throws InputError, ContextError
std::string stress_usage();
}  // namespace shadebench
