#pragma once
// `shadebench diff REFERENCE TEST`: the image metrics of two image files (EXR, or anything OIIO reads),
// as idiff and FLIP's tool print them, with the time each metric took.
#include <string>
#include <vector>

namespace shadebench {
int run_diff(const std::vector<std::string>& args);  // throws InputError
std::string diff_usage();
}  // namespace shadebench
