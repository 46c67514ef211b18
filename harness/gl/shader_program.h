#pragma once
// GLSL programs built from embedded .vert/.frag files, with compile-time #defines and #include
// "file" lines resolved against the embedded files (relative to the including file's folder).
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <glad/gl.h>

#include "harness/core/gl_choices.h"

namespace shadebench {
// Source text of an embedded shader with its #includes expanded. Throws std::runtime_error.
std::string load_shader_source(const std::string& path);

// A program's two stages as the driver gets them: #version, the defines, the expanded file.
struct ProgramSource {
  std::string vert_path, frag_path, vert, frag;
};
ProgramSource program_source(const std::string& vert_path, const std::string& frag_path, const ShaderDefines& defines);

class ShaderProgram {
 public:
  ShaderProgram() = default;
  // Compiles and links; throws std::runtime_error with the file and the driver's log on failure.
  explicit ShaderProgram(const ProgramSource& source);
  ShaderProgram(const std::string& vert_path, const std::string& frag_path, const ShaderDefines& defines)
      : ShaderProgram(program_source(vert_path, frag_path, defines)) {}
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

// Programs keyed by their full source (every define included), compiled once per process and context:
// cases whose programs differ only in values read from buffers share one. Destroy it before the context.
class ProgramCache {
 public:
  struct Lookup {
    std::shared_ptr<const ShaderProgram> program;
    double compile_ms = 0.0;  // what this lookup paid: the compile and link on a miss, 0 on a hit
    bool hit = false;
  };
  // Throws std::runtime_error as ShaderProgram does (a failed build is not cached).
  Lookup get(const std::string& vert_path, const std::string& frag_path, const ShaderDefines& defines);
  size_t size() const { return programs_.size(); }

 private:
  std::map<std::string, std::shared_ptr<const ShaderProgram>> programs_;
};

// A program compiled for one case (cache null) or taken from `cache`, timed around glFinish.
ProgramCache::Lookup build_program(ProgramCache* cache, const std::string& vert_path, const std::string& frag_path,
                                   const ShaderDefines& defines);

}  // namespace shadebench
