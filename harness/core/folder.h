#pragma once
// A folder the harness owns (a run folder, its images/ and scenes/, a cache), held open by descriptor.
// Every entry is reached relative to that descriptor without following a link: a sub-folder by
// openat(O_DIRECTORY | O_NOFOLLOW), a file read by openat(O_NOFOLLOW), a write through an exclusive
// temporary renamed over its target, a removal by unlinkat. So a link planted in the folder, before or
// while it is used, never leads a read, write, rename or removal outside it. The folder itself may be
// reached through links in the path the user gave: that path is theirs, its entries are ours.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace shadebench {

class Folder {
 public:
  enum class Create { No, Yes };
  // Opens (or creates, with its parents) the folder at `path`. Throws InputError naming `path`.
  static std::shared_ptr<const Folder> open(const std::string& path, Create create = Create::No);
  ~Folder();
  Folder(const Folder&) = delete;
  Folder& operator=(const Folder&) = delete;

  // A sub-folder, never a link: throws InputError "DIR/NAME: is a link ..." (or not a folder).
  std::shared_ptr<const Folder> sub(const std::string& name, Create create = Create::No) const;
  bool has(const std::string& name) const;         // an entry of that name, of any kind (links not followed)
  bool has_file(const std::string& name) const;    // a regular file (a link is not one)
  bool has_folder(const std::string& name) const;  // a sub-folder (a link is not one)
  // The whole of a regular file of at most `max_bytes`; `what` names its role in the message.
  std::string read(const std::string& name, uintmax_t max_bytes, const std::string& what) const;
  // Atomically: an exclusive temporary beside it, renamed over `name` (which replaces a link, never
  // writes through one). Throws WriteError.
  void write(const std::string& name, const std::string& content) const;
  void remove(const std::string& name) const;  // a file or a link (never what it points to); absent is fine
  size_t remove_temporaries() const;           // what an interrupted writer left here (not recursive)
  std::vector<std::string> names() const;      // every entry but . and ..
  // Throws InputError naming the first entry that is a symbolic link (a run folder holds data, never a
  // path to follow).
  void refuse_links() const;

  // For a library that wants a file name: "/proc/self/fd/N/NAME", resolved through this descriptor.
  // Use it to write (through a temporary) or to name a file just checked with has_file.
  std::string fd_path(const std::string& name) const;
  std::string fd_dir() const;                       // "/proc/self/fd/N": the folder itself, for path_inside (file_names.h)
  std::string path(const std::string& name) const;  // the name to show: "DIR/NAME"
  const std::string& shown() const { return shown_; }
  int fd() const { return fd_; }

 private:
  Folder(int fd, std::string shown);
  int fd_;
  std::string shown_;
};

// A regular file opened without following a link (O_NOFOLLOW | O_NONBLOCK, then fstat) and held open,
// so that what was checked is what is read: a library reads it through path(), "/proc/self/fd/N".
class OpenFile {
 public:
  // Null where `path` is missing, a link, or not a regular file (a FIFO, a folder): a cache's miss.
  static std::unique_ptr<OpenFile> open(const std::string& path);
  ~OpenFile();
  OpenFile(const OpenFile&) = delete;
  OpenFile& operator=(const OpenFile&) = delete;
  const std::string& path() const { return path_; }
  uintmax_t size() const { return size_; }

 private:
  OpenFile(int fd, uintmax_t size, const std::string& shown);
  int fd_;
  uintmax_t size_;
  std::string path_;
};

// The one refusal of a link inside a folder the harness owns (InputError naming `path`).
[[noreturn]] void refuse_link(const std::string& path);

// `text` (a path, or a message holding one) as a person would read it: every "/proc/self/fd/N" of an
// open Folder becomes the folder's own path (for messages from code that was given a descriptor's name).
std::string shown_path(const std::string& text);

}  // namespace shadebench
