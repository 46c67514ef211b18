#pragma once
// `shadebench info`: what the GL context is and which clock frame times would come from.
#include <string>
#include <vector>

namespace shadebench {
int run_info(const std::vector<std::string>& args);  // throws InputError, ContextError
std::string info_usage();
}  // namespace shadebench
