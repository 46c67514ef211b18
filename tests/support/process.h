#pragma once
// The built shadebench binary, run as a user runs it.
#include <string>

#include "tests/support/scenes.h"

namespace shadebench::test {

struct CommandResult {
  int exit_status = -1;
  std::string out, err;
};
// Runs shadebench with `args` (a shell-quoted string) after `env` (e.g. "env -u DISPLAY").
CommandResult run_shadebench(const std::string& args, const std::string& env = "");

}  // namespace shadebench::test
