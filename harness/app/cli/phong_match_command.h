#pragma once
// `shadebench phong-match`: the matched Phong exponents the *-phong-matched variants use, with the
// search's errors (harness/core/phong_match.h; docs/design.md, Approximations).
#include <string>
#include <vector>

namespace shadebench {
int run_phong_match(const std::vector<std::string>& args);  // throws InputError
std::string phong_match_usage();
}  // namespace shadebench
