#pragma once
// Files are written under a temporary name in the same folder and renamed into place, so that a crash
// never leaves a half-written CSV or image behind.
#include <functional>
#include <string>

namespace shadebench {
// Writes `content` to `path` atomically. Throws std::runtime_error naming the path.
void write_file_atomic(const std::string& path, const std::string& content);
// For writers that need a file name (images): `write(tmp_path)` writes the file, then it is renamed.
// The temporary name keeps the extension, since image libraries choose the format by it.
void write_via_temporary(const std::string& path, const std::function<void(const std::string& tmp)>& write);
}  // namespace shadebench
