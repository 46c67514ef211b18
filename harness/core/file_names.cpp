#include "harness/core/file_names.h"

#include <filesystem>
#include <stdexcept>

namespace shadebench {
namespace {
bool allowed(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-' || c == '+';
}
}  // namespace

std::string plain_name_problem(const std::string& name) {
  if (name.empty()) return "is empty";
  if (name.size() > kMaxNameLength) return "is longer than " + std::to_string(kMaxNameLength) + " characters";
  if (name[0] == '.' || name[0] == '-') return "starts with '" + std::string(1, name[0]) + "'";
  for (char c : name)
    if (!allowed(c)) return "contains '" + std::string(1, c) + "' (a name may hold letters, digits, '.', '_', '-' and '+')";
  return "";
}

bool is_plain_name(const std::string& name) { return plain_name_problem(name).empty(); }

std::string to_plain_name(const std::string& name) {
  std::string out;
  for (char c : name.substr(0, kMaxNameLength)) out += allowed(c) ? c : '_';
  if (out.empty()) out = "_";
  if (out[0] == '.' || out[0] == '-') out[0] = '_';
  return out;
}

std::string path_inside(const std::string& dir, const std::string& name) {
  if (!is_plain_name(name)) throw std::invalid_argument("'" + name + "' " + plain_name_problem(name) + ": not a file name");
  return (std::filesystem::path(dir) / name).string();
}

}  // namespace shadebench
