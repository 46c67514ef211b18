#pragma once
// Names that become file names (scene names, case ids): plain names only, so that every path derived
// from one stays inside the run folder.
#include <string>

namespace shadebench {

constexpr size_t kMaxNameLength = 100;

// Letters, digits, '.', '_', '-' and '+'; not starting with '.' or '-'; at most kMaxNameLength.
bool is_plain_name(const std::string& name);
// Why `name` is not plain ("" when it is), for messages.
std::string plain_name_problem(const std::string& name);
// `name` with every other character replaced by '_' (a leading '.' or '-' too), cut to the length.
std::string to_plain_name(const std::string& name);
// dir / name, after checking that `name` is plain (std::invalid_argument otherwise: a bug upstream).
std::string path_inside(const std::string& dir, const std::string& name);

}  // namespace shadebench
