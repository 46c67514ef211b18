#include "harness/app/sweep/processes.h"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <iostream>

#include "harness/core/input_error.h"

namespace shadebench {

int run_child(const std::string& program, const std::vector<std::string>& args) {
  std::vector<std::string> argv = {program};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargv;
  for (auto& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  std::cout.flush();
  std::cerr.flush();
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw InputError(std::string("cannot start a process: ") + std::strerror(errno));
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(2);  // the parent died before prctl took effect
    execv(program.c_str(), cargv.data());
    std::fprintf(stderr, "shadebench: cannot run %s: %s\n", program.c_str(), std::strerror(errno));
    _exit(2);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw InputError(std::string("waiting for a process: ") + std::strerror(errno));
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 2;
}

int run_processes(const std::vector<std::string>& argv, const std::string& out_dir, const std::vector<uint32_t>& processes) {
  int worst = 0;
  for (uint32_t k : processes) {
    std::vector<std::string> args(argv.begin() + 1, argv.end());
    args.insert(args.end(), {"--process", std::to_string(k), "--out", out_dir});
    const int status = run_child("/proc/self/exe", args);
    if (status > 128) {
      std::cerr << "shadebench: process " << k << " ended by signal " << status - 128 << " (" << strsignal(status - 128) << "); '"
                << out_dir << "' keeps what finished (--resume continues it)\n";
      return 2;
    }
    if (status == 2) return 2;  // it said why on one line
    worst = std::max(worst, status);
  }
  return worst;
}

}  // namespace shadebench
