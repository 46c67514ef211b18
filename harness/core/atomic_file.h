#pragma once
// Files are written under a temporary name in the same folder and renamed into place, so that a crash
// never leaves a half-written CSV or image behind. The temporary is created exclusively (mkstemps:
// O_CREAT|O_EXCL), so that a planted symlink of that name can never redirect the write.
#include <functional>
#include <stdexcept>
#include <string>

namespace shadebench {
// A file could not be written (a full disk, a file-size limit, no permission): the run cannot go on,
// whichever case was being written, so it is not one case's failure.
class WriteError : public std::runtime_error {
 public:
  explicit WriteError(const std::string& message) : std::runtime_error(message) {}
};

// Writes `content` to `path` atomically. Throws WriteError naming the path and the reason.
void write_file_atomic(const std::string& path, const std::string& content);
// For writers that need a file name (images): `write(tmp_path)` writes the file, then it is renamed.
// The temporary name keeps the extension, since image libraries choose the format by it.
void write_via_temporary(const std::string& path, const std::function<void(const std::string& tmp)>& write);
// Whether `name` (a file name, no folder) is one of these temporaries: ".NAME.tmp-XXXXXX.EXT".
bool is_temporary_name(const std::string& name);
}  // namespace shadebench
