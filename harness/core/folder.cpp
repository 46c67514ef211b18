#include "harness/core/folder.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>

#include "harness/core/atomic_file.h"
#include "harness/core/input_error.h"
#include "harness/core/input_file.h"

namespace shadebench {
namespace {
constexpr const char* kFdPrefix = "/proc/self/fd/";

// The open folders' own paths by descriptor, so that a message about "/proc/self/fd/N/x" names "DIR/x".
std::mutex shown_mutex;
std::map<int, std::string>& shown_by_fd() {
  static std::map<int, std::string> m;
  return m;
}

// A descriptor's path to show while it is open, and its end.
void remember_shown(int fd, const std::string& shown) {
  std::lock_guard<std::mutex> g(shown_mutex);
  shown_by_fd()[fd] = shown;
}
void close_shown(int fd) {
  {
    std::lock_guard<std::mutex> g(shown_mutex);
    shown_by_fd().erase(fd);
  }
  close(fd);
}

std::string join(const std::string& dir, const std::string& name) {
  if (name.empty()) return dir;
  return dir.empty() || dir.back() == '/' ? dir + name : dir + "/" + name;
}

// The one check of a name inside a folder: one component, never "." or "..".
void require_entry_name(const std::string& dir, const std::string& name) {
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos || name.find('\0') != std::string::npos)
    throw InputError(join(dir, name) + ": not a name inside " + dir);
}

bool stat_entry(int fd, const std::string& name, struct stat& st) { return fstatat(fd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0; }

}  // namespace

void refuse_link(const std::string& path) {
  throw InputError(path + ": is a symbolic link (a run folder holds data, never a path to follow: replace it with what it points to)");
}

Folder::Folder(int fd, std::string shown) : fd_(fd), shown_(std::move(shown)) { remember_shown(fd_, shown_); }
Folder::~Folder() { close_shown(fd_); }

std::shared_ptr<const Folder> Folder::open(const std::string& path, Create create) {
  if (path.empty()) throw InputError("'': not a folder name (an empty path)");
  if (create == Create::Yes) {
    std::error_code ec;
    std::filesystem::create_directories(path, ec);
    if (ec) throw InputError(path + ": cannot create the folder (" + ec.message() + ")");
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    throw InputError(path + (error == ENOTDIR ? ": not a folder" : ": cannot open the folder (" + std::string(std::strerror(error)) + ")"));
  }
  return std::shared_ptr<const Folder>(new Folder(fd, path));
}

std::shared_ptr<const Folder> Folder::sub(const std::string& name, Create create) const {
  require_entry_name(shown_, name);
  if (create == Create::Yes && mkdirat(fd_, name.c_str(), 0777) != 0 && errno != EEXIST)
    throw InputError(path(name) + ": cannot create the folder (" + std::strerror(errno) + ")");
  const int fd = openat(fd_, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    struct stat st {};
    if (stat_entry(fd_, name, st) && S_ISLNK(st.st_mode)) refuse_link(path(name));
    if (error == ENOTDIR) throw InputError(path(name) + ": not a folder");
    throw InputError(path(name) + ": cannot open the folder (" + std::strerror(error) + ")");
  }
  return std::shared_ptr<const Folder>(new Folder(fd, path(name)));
}

bool Folder::has(const std::string& name) const {
  struct stat st {};
  return stat_entry(fd_, name, st);
}
bool Folder::has_file(const std::string& name) const {
  struct stat st {};
  return stat_entry(fd_, name, st) && S_ISREG(st.st_mode);
}
bool Folder::has_folder(const std::string& name) const {
  struct stat st {};
  return stat_entry(fd_, name, st) && S_ISDIR(st.st_mode);
}

std::string Folder::read(const std::string& name, uintmax_t max_bytes, const std::string& what) const {
  require_entry_name(shown_, name);
  struct stat st {};
  if (stat_entry(fd_, name, st) && S_ISLNK(st.st_mode)) refuse_link(path(name));
  // O_NOFOLLOW: a link planted since is refused by open itself; O_NONBLOCK: a FIFO never blocks.
  const int fd = openat(fd_, name.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    if (error == ELOOP) refuse_link(path(name));
    throw InputError(path(name) + ": cannot read the " + what + " (" + std::strerror(error) + ")");
  }
  try {
    std::string text = read_open_file(fd, path(name), max_bytes, what);
    close(fd);
    return text;
  } catch (...) {
    close(fd);
    throw;
  }
}

void Folder::write(const std::string& name, const std::string& content) const {
  require_entry_name(shown_, name);
  write_file_atomic(fd_path(name), content);
}

void Folder::remove(const std::string& name) const {
  require_entry_name(shown_, name);
  unlinkat(fd_, name.c_str(), 0);
}

std::vector<std::string> Folder::names() const {
  std::vector<std::string> out;
  const int fd = dup(fd_);
  if (fd < 0) return out;
  DIR* d = fdopendir(fd);
  if (!d) {
    close(fd);
    return out;
  }
  rewinddir(d);
  while (const dirent* e = readdir(d)) {
    const std::string n = e->d_name;
    if (n != "." && n != "..") out.push_back(n);
  }
  closedir(d);
  return out;
}

size_t Folder::remove_temporaries() const {
  size_t removed = 0;
  for (const std::string& n : names())
    if (is_temporary_name(n) && unlinkat(fd_, n.c_str(), 0) == 0) ++removed;
  return removed;
}

void Folder::refuse_links() const {
  for (const std::string& n : names()) {
    struct stat st {};
    if (stat_entry(fd_, n, st) && S_ISLNK(st.st_mode)) refuse_link(path(n));
  }
}

std::string Folder::fd_path(const std::string& name) const {
  require_entry_name(shown_, name);
  return kFdPrefix + std::to_string(fd_) + "/" + name;
}

std::string Folder::fd_dir() const { return kFdPrefix + std::to_string(fd_); }

std::string Folder::path(const std::string& name) const { return join(shown_, name); }

OpenFile::OpenFile(int fd, uintmax_t size, const std::string& shown) : fd_(fd), size_(size), path_(kFdPrefix + std::to_string(fd)) {
  remember_shown(fd_, shown);
}
OpenFile::~OpenFile() { close_shown(fd_); }

std::unique_ptr<OpenFile> OpenFile::open(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return nullptr;
  struct stat st {};
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    close(fd);
    return nullptr;
  }
  return std::unique_ptr<OpenFile>(new OpenFile(fd, static_cast<uintmax_t>(st.st_size), shown_path(path)));
}

std::string shown_path(const std::string& text) {
  const std::string prefix = kFdPrefix;
  std::string out;
  size_t from = 0;
  std::lock_guard<std::mutex> g(shown_mutex);
  for (size_t at; (at = text.find(prefix, from)) != std::string::npos;) {
    size_t end = at + prefix.size();
    while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end]))) ++end;
    out += text.substr(from, at - from);
    const auto it = end > at + prefix.size() ? shown_by_fd().find(std::stoi(text.substr(at + prefix.size(), end - at - prefix.size())))
                                             : shown_by_fd().end();
    out += it == shown_by_fd().end() ? text.substr(at, end - at) : it->second;
    from = end;
  }
  return out + text.substr(from);
}

}  // namespace shadebench
