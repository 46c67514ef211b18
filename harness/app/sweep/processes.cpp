#include "harness/app/sweep/processes.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <iostream>

#include "harness/app/run_folder/run_lock.h"
#include "harness/core/input_error.h"

namespace shadebench {

int run_child(const std::string& program, const std::vector<std::string>& args, int lock_fd) {
  std::vector<std::string> argv = {program};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargv;
  for (auto& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  const std::string lock_number = std::to_string(lock_fd);
  std::cout.flush();
  std::cerr.flush();
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw InputError(std::string("cannot start a process: ") + std::strerror(errno));
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(2);  // the parent died before prctl took effect
    if (lock_fd >= 0) {
      fcntl(lock_fd, F_SETFD, 0);  // this copy of the descriptor table only: open across exec
      setenv(run_lock_variable(), lock_number.c_str(), 1);
    } else {
      unsetenv(run_lock_variable());
    }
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
    const int status = run_child("/proc/self/exe", args, run_lock_descriptor(out_dir));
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
