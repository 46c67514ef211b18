#include "harness/app/run_folder/run_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>

#include "harness/app/run_folder/run_folder.h"
#include "harness/core/atomic_file.h"
#include "harness/core/folder.h"
#include "harness/core/input_error.h"

namespace shadebench {
namespace fs = std::filesystem;
namespace {
constexpr const char* kTokenVariable = "SHADEBENCH_RUN_LOCK";  // "FD": the parent's locked descriptor, open across exec

struct Held {
  int fd = -1;
  bool inherited = false;  // the parent's lock, worked under (its pid is the one .lock shows)
  bool claimed = false;
};
std::mutex held_mutex;
std::map<std::string, Held> held;  // canonical folder -> the descriptor whose flock this process holds

long holder_pid(int fd) {
  char buf[32] = {};
  const ssize_t n = pread(fd, buf, sizeof buf - 1, 0);
  return n > 0 ? std::strtol(buf, nullptr, 10) : 0;
}

bool same_file(int a, const struct stat& b) {
  struct stat sa {};
  return fstat(a, &sa) == 0 && sa.st_dev == b.st_dev && sa.st_ino == b.st_ino;
}

// The descriptor a parent run handed this process, when it is this folder's .lock and holds its flock
// (a descriptor shares its open file's lock, so flock on it succeeds at once). Anything else: -1.
int inherited_lock(const Folder& folder) {
  const char* token = std::getenv(kTokenVariable);
  if (!token || !*token) return -1;
  char* end = nullptr;
  const long fd = std::strtol(token, &end, 10);
  struct stat lock_file {};
  if (*end || fd < 3 || fd > 1 << 20 || fstatat(folder.fd(), kLockFile, &lock_file, AT_SYMLINK_NOFOLLOW) != 0 ||
      !S_ISREG(lock_file.st_mode))
    return -1;
  const int d = static_cast<int>(fd);
  if (!same_file(d, lock_file) || flock(d, LOCK_EX | LOCK_NB) != 0) return -1;
  fcntl(d, F_SETFD, FD_CLOEXEC);  // our own children get it through run_lock_token, like ours
  return d;
}
}  // namespace

void lock_run_folder(const std::string& dir) {
  const std::string key = fs::weakly_canonical(dir).string();
  std::lock_guard<std::mutex> guard(held_mutex);
  if (held.count(key)) return;
  const auto folder = Folder::open(dir);
  if (const int fd = inherited_lock(*folder); fd >= 0) {
    held[key] = Held{fd, true, false};
    return;
  }
  const std::string path = folder->path(kLockFile);
  const int fd = openat(folder->fd(), kLockFile, O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0 && errno == ELOOP) refuse_link(path);
  if (fd < 0) throw InputError("--out: cannot lock '" + dir + "' (" + path + ": " + std::strerror(errno) + ")");
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    const long pid = holder_pid(fd);
    close(fd);
    if (error == EWOULDBLOCK)
      throw InputError("--out: '" + dir + "' is in use by another shadebench run (pid " + (pid > 0 ? std::to_string(pid) : "unknown") +
                       "); wait for it, or choose another --out");
    throw InputError("--out: cannot lock '" + dir + "' (" + std::strerror(error) + ")");
  }
  held[key] = Held{fd, false, false};  // kept open (and locked) until the process ends
}

void claim_run_folder(const std::string& dir) {
  const std::string key = fs::weakly_canonical(dir).string();
  std::lock_guard<std::mutex> guard(held_mutex);
  auto it = held.find(key);
  if (it == held.end() || it->second.claimed) return;
  it->second.claimed = true;
  // The holder's pid: this process's, or its parent's, whose lock it works under.
  const std::string pid = std::to_string(it->second.inherited ? getppid() : getpid()) + "\n";
  if (ftruncate(it->second.fd, 0) != 0 || pwrite(it->second.fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size()))
    throw InputError("--out: cannot lock '" + dir + "' (writing " + (fs::path(dir) / kLockFile).string() + ": " + std::strerror(errno) +
                     ")");
  const auto folder = Folder::open(dir);
  folder->remove_temporaries();
  for (const char* sub : {kImagesDir, kScenesDir})
    if (folder->has_folder(sub)) folder->sub(sub)->remove_temporaries();
}

int run_lock_descriptor(const std::string& dir) {
  std::lock_guard<std::mutex> guard(held_mutex);
  auto it = held.find(fs::weakly_canonical(dir).string());
  return it == held.end() ? -1 : it->second.fd;
}

const char* run_lock_variable() { return kTokenVariable; }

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
