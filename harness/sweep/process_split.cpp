#include "harness/sweep/process_split.h"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cerrno>
#include <cstring>
#include <iostream>

#include "harness/input_error.h"
#include "harness/sweep/runner.h"

namespace shadebench {

size_t last_round_of_process(size_t k, size_t n, size_t rounds) { return k * rounds / n; }

namespace {
// Starts one process and waits for it; its exit status, or -signal when a signal ended it.
int run_child(const std::vector<std::string>& argv) {
  std::vector<char*> cargv;
  for (const auto& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
  cargv.push_back(nullptr);
  std::cout.flush();
  std::cerr.flush();
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw InputError(std::string("--processes: cannot start a process: ") + std::strerror(errno));
  if (pid == 0) {
    // A process whose parent is stopped (a cancelled CI job) stops too, instead of writing on into a
    // folder that a retry with --resume may already be continuing.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(2);  // the parent died before prctl took effect
    execv("/proc/self/exe", cargv.data());
    std::fprintf(stderr, "shadebench: --processes: cannot run /proc/self/exe: %s\n", std::strerror(errno));
    _exit(2);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw InputError(std::string("--processes: waiting for a process: ") + std::strerror(errno));
  if (WIFSIGNALED(status)) return -WTERMSIG(status);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 2;
}
}  // namespace

int run_in_processes(const RunOptions& o) {
  const std::string out_dir = o.out_dir.empty() ? default_run_dir() : o.out_dir;
  int worst = 0;
  for (size_t k = 1; k <= o.processes; ++k) {
    // The recorded command line, with the folder fixed and this process's share; options given later
    // override earlier ones, so appending them is enough.
    std::vector<std::string> argv = o.command_line;
    argv.insert(argv.end(), {"--out", out_dir, "--stop-after-round", std::to_string(last_round_of_process(k, o.processes, o.rounds))});
    if (k > 1 || o.resume) argv.push_back("--resume");
    const int status = run_child(argv);
    if (status < 0) {
      std::cerr << "shadebench: process " << k << " of " << o.processes << " was ended by signal " << -status << " ("
                << strsignal(-status) << "); '" << out_dir << "' keeps what it finished (--resume continues it)\n";
      return 2;
    }
    if (status == 2) return 2;  // it said why on one line
    worst = std::max(worst, status);
  }
  return worst;
}

}  // namespace shadebench
