#include "harness/app/run_folder/run_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>

#include "harness/app/run_folder/run_folder.h"
#include "harness/core/atomic_file.h"
#include "harness/core/input_error.h"

namespace shadebench {
namespace fs = std::filesystem;
namespace {
std::mutex held_mutex;
std::map<std::string, int> held;  // canonical folder -> the descriptor whose flock this process holds (-1: the parent's)

long holder_pid(int fd) {
  char buf[32] = {};
  const ssize_t n = pread(fd, buf, sizeof buf - 1, 0);
  return n > 0 ? std::strtol(buf, nullptr, 10) : 0;
}
}  // namespace

void lock_run_folder(const std::string& dir) {
  const std::string key = fs::weakly_canonical(dir).string();
  std::lock_guard<std::mutex> guard(held_mutex);
  if (held.count(key)) return;
  const std::string path = (fs::path(dir) / kLockFile).string();
  const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError("--out: cannot lock '" + dir + "' (" + path + ": " + std::strerror(errno) + ")");
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    const long pid = holder_pid(fd);
    close(fd);
    if (error == EWOULDBLOCK && pid > 0 && pid == static_cast<long>(getppid())) {
      held[key] = -1;  // our parent's run: never taken over here, even once the parent is gone (PDEATHSIG ends us)
      return;
    }
    if (error == EWOULDBLOCK)
      throw InputError("--out: '" + dir + "' is in use by another shadebench run (pid " + (pid > 0 ? std::to_string(pid) : "unknown") +
                       "); wait for it, or choose another --out");
    throw InputError("--out: cannot lock '" + dir + "' (" + std::strerror(error) + ")");
  }
  const std::string pid = std::to_string(getpid()) + "\n";
  if (ftruncate(fd, 0) != 0 || pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    close(fd);
    throw InputError("--out: cannot lock '" + dir + "' (writing " + path + ")");
  }
  held[key] = fd;  // kept open (and locked) until the process ends
  remove_temporaries(dir);
  for (const char* sub : {kImagesDir, kScenesDir})
    if (fs::is_directory(fs::path(dir) / sub)) remove_temporaries((fs::path(dir) / sub).string());
}

bool holds_only_run_leftovers(const std::string& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (is_temporary_name(name)) continue;
    // The tables a start writes hold their header at most; a lock holds a pid. Anything more is someone's data.
    const bool table = name == kResultsFile || name == kFramesFile || name == kCalibrationFile;
    if (table || name == kLockFile) {
      if (!e.is_regular_file() || e.is_symlink() || e.file_size(ec) > 4096) return false;
      std::ifstream in(e.path());
      std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      const size_t newlines = static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
      if (table ? newlines > 1 : text.find_first_not_of("0123456789\n") != std::string::npos) return false;
      continue;
    }
    if ((name == kImagesDir || name == kScenesDir) && e.is_directory() && !e.is_symlink()) {
      for (const auto& f : fs::directory_iterator(e.path(), ec))
        if (!is_temporary_name(f.path().filename().string())) return false;
      continue;
    }
    return false;
  }
  return !ec;
}

}  // namespace shadebench
