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
// Runs any shell command line, capturing its output the same way.
CommandResult run_command(const std::string& command);

}  // namespace shadebench::test
