#pragma once
// GLSL programs built from embedded .vert/.frag files, with compile-time #defines and #include
// "file" lines resolved against the embedded files (relative to the including file's folder).
#include <string>
#include <utility>
#include <vector>

#include <glad/gl.h>

namespace shadebench {

using ShaderDefines = std::vector<std::pair<std::string, std::string>>;

// Source text of an embedded shader with its #includes expanded. Throws std::runtime_error.
std::string load_shader_source(const std::string& path);

class ShaderProgram {
 public:
  ShaderProgram() = default;
  // Compiles and links; throws std::runtime_error with the file and the driver's log on failure.
  ShaderProgram(const std::string& vert_path, const std::string& frag_path, const ShaderDefines& defines);
  ~ShaderProgram();
  ShaderProgram(ShaderProgram&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
  ShaderProgram& operator=(ShaderProgram&& o) noexcept {
    std::swap(id_, o.id_);
    return *this;
  }
  GLuint id() const { return id_; }
  GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }

 private:
  GLuint id_ = 0;
};

}  // namespace shadebench
