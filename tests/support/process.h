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

// A small, fast sweep: 2 triangle counts x 3 variants at 64x36, 3 frames a case over 2 rounds (add --out).
extern const std::string kSweep;
// kSweep's run folder, made once per build of shadebench (under the build folder) and shared by every
// test that only reads one: copy it before changing anything. Tests that ask at once wait for the first.
const std::string& shared_sweep_run();  // its run's standard output is in the file beside it, FOLDER.out

}  // namespace shadebench::test
