#pragma once
// Parsing of command-line values: counts (1e3), lists (1,8,64), geometric ranges (1e3..1e6x10) and
// sizes (640x360). Every failure is an InputError naming the option and the value.
#include <cstddef>
#include <string>
#include <vector>

#include "harness/core/image.h"

namespace shadebench {

constexpr size_t kMaxListValues = 1000;             // values in one list option, ranges expanded
constexpr size_t kMaxSide = 16384;                  // --size, a side
constexpr size_t kMinSide = 11;                     // --size, a side: SSIM's 11x11 window (harness/core/metrics/ssim.cpp)
constexpr size_t kMaxPixels = size_t{7680} * 4320;  // --size, pixels: 8K UHD (about 2 GiB of targets and reference)

// `--option=value` as the two arguments `--option` `value`, so that every command's parser takes both
// spellings; anything else is kept as it is.
std::vector<std::string> split_option_values(const std::vector<std::string>& args);

// A non-negative integer, written plainly or in scientific notation ("1e6", "2.5e3").
size_t parse_count(const std::string& option, const std::string& text);
double parse_number(const std::string& option, const std::string& text);  // finite
// "1,8,64", "1e3..1e6x10" (from 1e3, times 10, up to 1e6), or mixtures "1,2..16x2".
std::vector<size_t> parse_count_list(const std::string& option, const std::string& text);
std::vector<Size> parse_size_list(const std::string& option, const std::string& text);
// "I/N", 1 <= I <= N <= kMaxShards: the one reading of a shard, on the command line and in meta.json.
constexpr size_t kMaxShards = 10000;  // a run's cases at most: more shards would all be empty
std::pair<size_t, size_t> parse_shard(const std::string& option, const std::string& text);
// A folder option's value: never empty (an empty --out would fall back to the default folder).
std::string parse_folder(const std::string& option, const std::string& text);
std::vector<std::string> parse_name_list(const std::string& option, const std::string& text);

}  // namespace shadebench
