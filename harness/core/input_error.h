#pragma once
// Bad input from the user (options, scene files): reported as one line on stderr, exit status 2.
#include <stdexcept>
#include <string>

namespace shadebench {
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// A message as one printable line: every control byte (a newline in a scene's name, an escape
// sequence in a path) shown as \n, \t or \xNN. The one place every error passes before stderr.
inline std::string one_line(const std::string& message) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned char c : message) {
    if (c == '\n')
      out += "\\n";
    else if (c == '\t')
      out += "\\t";
    else if (c < 0x20 || c == 0x7f)
      out += std::string("\\x") + hex[c >> 4] + hex[c & 15];
    else
      out += static_cast<char>(c);
  }
  return out;
}
}  // namespace shadebench
