#pragma once
// `shadebench merge OUT_DIR RUN_DIR...`: joins the folders of `--shard I/N` runs into one run folder
// that `compare` and the report accept. Runs of different configurations or renderers are refused.
#include <string>
#include <vector>

namespace shadebench {
int run_merge(const std::vector<std::string>& args);  // throws InputError
std::string merge_usage();
}  // namespace shadebench
