#include "tests/support/process.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "harness/core/content_hash.h"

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

const std::string kSweep =
    "run --triangles 1e3,4e3 --lights 1 --size 64x36 --variants simple,pixel,lightmap --frames 3 "
    "--min-time 0 --rounds 2 --quiet --ref-cache none ";

const std::string& shared_sweep_run() {
  static const std::string dir = [] {
    namespace fs = std::filesystem;
    char key[20];
    // The binary and the sweep's options: a change to either makes another folder.
    std::snprintf(key, sizeof key, "%016llx",
                  static_cast<unsigned long long>(ContentHash().add(hash_file(SHADEBENCH_BINARY)).add(kSweep).value()));
    const fs::path root = fs::path(SHADEBENCH_BUILD_DIR) / "test-runs", done = root / (std::string("sweep-") + key);
    fs::create_directories(root);
    const int lock = ::open((root / ".lock").c_str(), O_CREAT | O_RDWR, 0644);
    if (lock < 0 || flock(lock, LOCK_EX) != 0) throw std::runtime_error("cannot lock " + (root / ".lock").string());
    if (!fs::exists(done)) {  // made beside, then renamed: a half-made folder is never shared
      const fs::path stage = root / ("making-" + std::to_string(getpid()));
      fs::remove_all(stage);
      const CommandResult r = run_shadebench(kSweep + "--out " + stage.string());
      if (r.exit_status != 0) throw std::runtime_error("the shared sweep failed: " + r.err);
      std::FILE* out = std::fopen((done.string() + ".out").c_str(), "w");
      if (out) std::fputs(r.out.c_str(), out), std::fclose(out);
      fs::rename(stage, done);
    }
    ::close(lock);
    return done.string();
  }();
  return dir;
}

}  // namespace shadebench::test
