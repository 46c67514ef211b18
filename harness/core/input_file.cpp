#include "harness/core/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "harness/core/input_error.h"

namespace shadebench {
namespace {
std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string size_text(uintmax_t bytes) { return bytes >= kMiB ? std::to_string(bytes / kMiB) + " MiB" : std::to_string(bytes) + " bytes"; }

void check(const std::string& path, const struct stat& st, uintmax_t max_bytes, const std::string& what) {
  if (!S_ISREG(st.st_mode)) throw InputError(path + ": the " + what + " is " + kind_of(st.st_mode) + ", not a regular file");
  if (static_cast<uintmax_t>(st.st_size) > max_bytes)
    throw InputError(path + ": the " + what + " is " + size_text(static_cast<uintmax_t>(st.st_size)) + ", more than the " +
                     size_text(max_bytes) + " it may be");
}
}  // namespace

bool input_exists(const std::string& path, const std::string& what) {
  struct stat st {};
  if (stat(path.c_str(), &st) == 0) return true;
  if (errno == ENOENT || errno == ENOTDIR) return false;
  throw InputError(path + ": cannot look up the " + what + " (" + std::strerror(errno) + ")");
}

void require_regular_file(const std::string& path, uintmax_t max_bytes, const std::string& what) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) throw InputError(path + ": cannot read the " + what + " (" + std::strerror(errno) + ")");
  check(path, st, max_bytes, what);
}

std::string read_open_file(int fd, const std::string& path, uintmax_t max_bytes, const std::string& what) {
  struct stat st {};
  if (fstat(fd, &st) != 0) throw InputError(path + ": cannot read the " + what + " (" + std::strerror(errno) + ")");
  check(path, st, max_bytes, what);
  std::string text(static_cast<size_t>(st.st_size), '\0');
  size_t got = 0;
  while (got < text.size()) {
    const ssize_t n = read(fd, text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path + ": cannot read the " + what + " (" + std::strerror(errno) + ")");
    if (n == 0) break;  // shrank while read
    got += static_cast<size_t>(n);
  }
  text.resize(got);
  return text;
}

std::string read_regular_file(const std::string& path, uintmax_t max_bytes, const std::string& what) {
  require_regular_file(path, max_bytes, what);
  // O_NONBLOCK: if the path became a FIFO since the check, open returns at once and fstat refuses it.
  const int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw InputError(path + ": cannot open the " + what + " (" + std::strerror(errno) + ")");
  try {
    std::string text = read_open_file(fd, path, max_bytes, what);
    close(fd);
    return text;
  } catch (...) {
    close(fd);
    throw;
  }
}

}  // namespace shadebench
