#include "harness/core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <new>
#include <stdexcept>

namespace shadebench {
namespace fs = std::filesystem;
namespace {
constexpr const char* kTemporaryMark = ".tmp-";

// Creates ".NAME.tmp-XXXXXX.EXT" beside `p` exclusively and returns its open descriptor and path.
int create_temporary(const fs::path& p, std::string& tmp) {
  const std::string ext = p.extension().string();
  tmp = (p.parent_path() / ("." + p.filename().string() + kTemporaryMark + "XXXXXX" + ext)).string();
  const int fd = mkostemps(tmp.data(), static_cast<int>(ext.size()), O_CLOEXEC);
  if (fd < 0) throw WriteError(p.string() + ": cannot create a temporary file beside it (" + std::strerror(errno) + ")");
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

size_t remove_temporaries(const std::string& dir) {
  size_t removed = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (is_temporary_name(entry.path().filename().string()) && fs::remove(entry.path(), ec)) ++removed;
  return removed;
}

void write_via_temporary(const std::string& path, const std::function<void(const std::string& tmp)>& write) {
  std::string tmp;
  close(create_temporary(fs::path(path), tmp));
  try {
    write(tmp);
    fs::rename(tmp, path);
  } catch (const WriteError&) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  } catch (const std::bad_alloc&) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  } catch (const std::exception& e) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw WriteError(e.what());
  }
}

void write_file_atomic(const std::string& path, const std::string& content) {
  std::string tmp;
  const int fd = create_temporary(fs::path(path), tmp);
  size_t done = 0;
  int error = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error = n < 0 ? errno : ENOSPC;
      break;
    }
    done += static_cast<size_t>(n);
  }
  if (close(fd) != 0 && !error) error = errno;
  std::error_code ec;
  if (error) {
    fs::remove(tmp, ec);
    throw WriteError(path + ": cannot write (" + std::strerror(error) + ")");
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw WriteError(path + ": cannot write (" + ec.message() + ")");
  }
}

}  // namespace shadebench
