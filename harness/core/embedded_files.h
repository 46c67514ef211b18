#pragma once
// Files embedded into the binary at build time (cmake/embed_files.cmake): shaders and built-in scenes.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadebench {
// Contents of the embedded file at `path` (relative to the source root, e.g. "variants/pixel/pixel.frag").
std::optional<std::string_view> embedded_file(const std::string& path);
std::vector<std::string> embedded_file_names();
}  // namespace shadebench
