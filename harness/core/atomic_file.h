#pragma once
// Files are written under a temporary name in the same folder and renamed into place, so that a crash
// never leaves a half-written CSV or image behind. The temporary is created exclusively (mkstemps:
// O_CREAT|O_EXCL), so that a planted symlink of that name can never redirect the write.
#include <functional>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>

namespace shadebench {
// A file could not be written (a full disk, a file-size limit, no permission): the run cannot go on,
// whichever case was being written, so it is not one case's failure.
class WriteError : public std::runtime_error {
 public:
  explicit WriteError(const std::string& message) : std::runtime_error(message) {}
};

// Writes `content` to `path` atomically. Throws WriteError naming the path and the reason.
void write_file_atomic(const std::string& path, const std::string& content);
// The same for content in parts, written in order to the one exclusive temporary (no copy joins them).
void write_file_atomic(const std::string& path, std::initializer_list<std::string_view> parts);
// Whether `name` (a file name, no folder) is one of these temporaries: ".NAME.tmp-XXXXXX.EXT".
bool is_temporary_name(const std::string& name);
}  // namespace shadebench
