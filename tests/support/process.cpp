#include "tests/support/process.h"

#include <sys/wait.h>

#include <cstdlib>

namespace shadebench::test {

CommandResult run_shadebench(const std::string& args, const std::string& env) {
  return run_command(env + " " + SHADEBENCH_BINARY + " " + args);
}

CommandResult run_command(const std::string& command) {
  static int counter = 0;
  const std::string base = temp_dir("cmd" + std::to_string(counter++));
  const std::string out = base + "/out.txt", err = base + "/err.txt";
  const std::string cmd = command + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

}  // namespace shadebench::test
