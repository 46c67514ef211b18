#include "harness/app/cli/parse.h"

#include <cctype>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "harness/core/input_error.h"

namespace shadebench {
namespace {
std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) parts.push_back(cur);
  if (!s.empty() && s.back() == sep) parts.push_back("");
  return parts;
}
[[noreturn]] void bad(const std::string& option, const std::string& text, const std::string& why) {
  throw InputError(option + ": '" + text + "': " + why);
}
}  // namespace

std::vector<std::string> split_option_values(const std::vector<std::string>& args) {
  std::vector<std::string> out;
  for (const std::string& a : args) {
    const size_t eq = a.find('=');
    if (a.rfind("--", 0) == 0 && eq != std::string::npos && eq > 2) {
      out.push_back(a.substr(0, eq));
      out.push_back(a.substr(eq + 1));
    } else {
      out.push_back(a);
    }
  }
  return out;
}

double parse_number(const std::string& option, const std::string& text) {
  if (text.empty()) bad(option, text, "expected a number");
  char* end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  // strtod skips leading white space and reads hex floats: a number here is the plain decimal kind.
  if (end != text.c_str() + text.size() || std::isspace(static_cast<unsigned char>(text[0])) ||
      text.find_first_of("xX") != std::string::npos)
    bad(option, text, "not a number");
  if (!std::isfinite(v)) bad(option, text, "not a finite number");
  return v;
}

size_t parse_count(const std::string& option, const std::string& text) {
  double v = parse_number(option, text);
  if (v < 0) bad(option, text, "must not be negative");
  if (v != std::floor(v)) bad(option, text, "must be a whole number");
  if (v > 1e15) bad(option, text, "too large");
  return static_cast<size_t>(v);
}

std::vector<size_t> parse_count_list(const std::string& option, const std::string& text) {
  if (text.empty()) bad(option, text, "empty list");
  std::vector<size_t> out;
  for (const std::string& item : split(text, ',')) {
    if (item.empty()) bad(option, text, "empty list item");
    if (out.size() > kMaxListValues) bad(option, text.substr(0, 40) + "...", "more than " + std::to_string(kMaxListValues) + " values");
    auto dots = item.find("..");
    if (dots == std::string::npos) {
      out.push_back(parse_count(option, item));
      continue;
    }
    auto x = item.find('x', dots);
    if (x == std::string::npos) bad(option, item, "a range needs a factor: FROM..TOxFACTOR, e.g. 1e3..1e6x10");
    size_t from = parse_count(option, item.substr(0, dots));
    size_t to = parse_count(option, item.substr(dots + 2, x - dots - 2));
    double factor = parse_number(option, item.substr(x + 1));
    if (factor <= 1.0) bad(option, item, "the range factor must exceed 1");
    if (from == 0) bad(option, item, "a geometric range cannot start at 0");
    if (to < from) bad(option, item, "the range ends below its start");
    // Counted before it is expanded: 2..1e15x1.000001 would be 35 million values.
    const double steps = std::floor(std::log(static_cast<double>(to) / static_cast<double>(from)) / std::log(factor) + 1e-9) + 1.0;
    if (steps > static_cast<double>(kMaxListValues))
      bad(option, item,
          "the range gives " + std::to_string(static_cast<long long>(steps)) + " values, more than " + std::to_string(kMaxListValues));
    double v = static_cast<double>(from);
    for (int k = 0; k < static_cast<int>(steps); ++k, v *= factor) out.push_back(static_cast<size_t>(std::llround(v)));
    if (out.size() > kMaxListValues) bad(option, text.substr(0, 40) + "...", "more than " + std::to_string(kMaxListValues) + " values");
  }
  return out;
}

std::vector<Size> parse_size_list(const std::string& option, const std::string& text) {
  if (text.empty()) bad(option, text, "empty list");
  std::vector<Size> out;
  for (const std::string& item : split(text, ',')) {
    auto x = item.find('x');
    if (x == std::string::npos) bad(option, item, "expected WIDTHxHEIGHT, e.g. 640x360");
    size_t w = parse_count(option, item.substr(0, x)), h = parse_count(option, item.substr(x + 1));
    if (w < kMinSide || h < kMinSide)
      bad(option, item, "smaller than " + std::to_string(kMinSide) + " a side (the 11x11 window of SSIM, which scores every case)");
    if (w > kMaxSide || h > kMaxSide || w * h > kMaxPixels)
      bad(option, item, "larger than " + std::to_string(kMaxSide) + " a side or " + std::to_string(kMaxPixels) + " pixels (7680x4320)");
    out.push_back(Size{static_cast<int>(w), static_cast<int>(h)});
  }
  return out;
}

std::pair<size_t, size_t> parse_shard(const std::string& option, const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) bad(option, text, "expected I/N, e.g. 2/4");
  const size_t i = parse_count(option, text.substr(0, slash)), n = parse_count(option, text.substr(slash + 1));
  if (n < 1 || i < 1 || i > n) bad(option, text, "needs 1 <= I <= N");
  if (n > kMaxShards) bad(option, text, "more than " + std::to_string(kMaxShards) + " shards (a run holds at most that many cases)");
  return {i, n};
}

std::string parse_folder(const std::string& option, const std::string& text) {
  if (text.empty()) throw InputError(option + ": '' is not a folder (an empty path)");
  // A path the system cannot look up (a name past NAME_MAX, the whole past PATH_MAX) is refused here,
  // not by the first call that touches it.
  bool too_long = text.size() >= PATH_MAX;
  size_t component = 0;
  for (char c : text) {
    component = c == '/' ? 0 : component + 1;
    too_long = too_long || component > NAME_MAX;
  }
  if (too_long)
    bad(option, text.substr(0, 40) + "...",
        "a path longer than the system allows (" + std::to_string(NAME_MAX) + " a name, " + std::to_string(PATH_MAX) + " in all)");
  return text;
}

std::vector<std::string> parse_name_list(const std::string& option, const std::string& text) {
  std::vector<std::string> out = split(text, ',');
  if (out.size() > kMaxListValues) bad(option, text.substr(0, 40) + "...", "more than " + std::to_string(kMaxListValues) + " items");
  if (out.empty()) bad(option, text, "empty list");
  for (const auto& s : out)
    if (s.empty()) bad(option, text, "empty list item");
  return out;
}

}  // namespace shadebench
