#include "harness/core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <new>
#include <stdexcept>

#include "harness/core/folder.h"

namespace shadebench {
namespace fs = std::filesystem;
namespace {
constexpr const char* kTemporaryMark = ".tmp-";

// Creates ".NAME.tmp-XXXXXX.EXT" beside `p` exclusively and returns its open descriptor and path.
int create_temporary(const fs::path& p, std::string& tmp) {
  const std::string ext = p.extension().string();
  tmp = (p.parent_path() / ("." + p.filename().string() + kTemporaryMark + "XXXXXX" + ext)).string();
  const int fd = mkostemps(tmp.data(), static_cast<int>(ext.size()), O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    struct stat st {};
    if (stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) throw WriteError(shown_path(p.string()) + ": cannot write (a folder is there)");
    throw WriteError(shown_path(p.string()) + ": cannot create a temporary file beside it (" + std::strerror(error) + ")");
  }
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);  // mkstemps makes 0600; the result should read like any other output file
  return fd;
}
}  // namespace

bool is_temporary_name(const std::string& name) {
  const auto at = name.rfind(kTemporaryMark);
  return !name.empty() && name[0] == '.' && at != std::string::npos && name.size() >= at + 5 + 6;
}

void write_file_atomic(const std::string& path, const std::string& content) { write_file_atomic(path, {std::string_view(content)}); }

void write_file_atomic(const std::string& path, std::initializer_list<std::string_view> parts) {
  std::string tmp;
  const int fd = create_temporary(fs::path(path), tmp);
  int error = 0;
  for (const std::string_view content : parts) {
    size_t done = 0;
    while (!error && done < content.size()) {
      const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        error = n < 0 ? errno : ENOSPC;
        break;
      }
      done += static_cast<size_t>(n);
    }
  }
  if (close(fd) != 0 && !error) error = errno;
  std::error_code ec;
  if (error) {
    fs::remove(tmp, ec);
    throw WriteError(shown_path(path) + ": cannot write (" + std::strerror(error) + ")");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    error = errno;
    fs::remove(tmp, ec);
    throw WriteError(shown_path(path) + ": cannot write (" + (error == EISDIR ? std::string("a folder is there") : std::strerror(error)) +
                     ")");
  }
}

}  // namespace shadebench
