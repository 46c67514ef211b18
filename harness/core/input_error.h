#pragma once
// Bad input from the user (options, scene files): reported as one line on stderr, exit status 2.
#include <stdexcept>
#include <string>

namespace shadebench {
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};
}  // namespace shadebench
