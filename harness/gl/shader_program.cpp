#include "harness/gl/shader_program.h"

#include <chrono>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "harness/core/embedded_files.h"

namespace shadebench {
namespace {
std::string expand_includes(const std::string& path, int depth) {
  if (depth > 8) throw std::runtime_error(path + ": #include nested too deeply");
  auto text = embedded_file(path);
  if (!text) throw std::runtime_error("shader file '" + path + "' is not embedded in this build");
  std::istringstream in{std::string(*text)};
  std::ostringstream out;
  std::string line;
  while (std::getline(in, line)) {
    auto pos = line.find("#include");
    if (pos != std::string::npos && line.find_first_not_of(" \t") == pos) {
      auto q1 = line.find('"', pos), q2 = line.rfind('"');
      if (q1 == std::string::npos || q2 <= q1) throw std::runtime_error(path + ": malformed #include: " + line);
      std::filesystem::path inc = std::filesystem::path(path).parent_path() / line.substr(q1 + 1, q2 - q1 - 1);
      out << expand_includes(inc.lexically_normal().string(), depth + 1) << "\n";
    } else {
      out << line << "\n";
    }
  }
  return out.str();
}

std::string stage_source(const std::string& path, const ShaderDefines& defines) {
  std::string body = expand_includes(path, 0);
  // #version must come first: take it from the file, then the defines, then the rest.
  std::string version = "#version 450 core\n";
  if (body.rfind("#version", 0) == 0) {
    auto nl = body.find('\n');
    version = body.substr(0, nl + 1);
    body = body.substr(nl + 1);
  }
  std::string prelude;
  for (const auto& [name, value] : defines) prelude += "#define " + name + " " + value + "\n";
  return version + prelude + "#line 2\n" + body;
}

GLuint compile(GLenum stage, const std::string& path, const std::string& source) {
  GLuint shader = glCreateShader(stage);
  const char* src = source.c_str();
  glShaderSource(shader, 1, &src, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<size_t>(std::max(len, 1)), '\0');
    glGetShaderInfoLog(shader, len, nullptr, log.data());
    glDeleteShader(shader);
    throw std::runtime_error(path + ": shader does not compile: " + log);
  }
  return shader;
}
}  // namespace

std::string load_shader_source(const std::string& path) { return expand_includes(path, 0); }

ProgramSource program_source(const std::string& vert_path, const std::string& frag_path, const ShaderDefines& defines) {
  return ProgramSource{vert_path, frag_path, stage_source(vert_path, defines), stage_source(frag_path, defines)};
}

ShaderProgram::ShaderProgram(const ProgramSource& source) {
  const std::string& vert_path = source.vert_path;
  const std::string& frag_path = source.frag_path;
  GLuint vs = compile(GL_VERTEX_SHADER, vert_path, source.vert);
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, frag_path, source.frag);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glLinkProgram(id_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetProgramiv(id_, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<size_t>(std::max(len, 1)), '\0');
    glGetProgramInfoLog(id_, len, nullptr, log.data());
    glDeleteProgram(id_);
    id_ = 0;
    throw std::runtime_error(vert_path + " + " + frag_path + ": program does not link: " + log);
  }
}

ShaderProgram::~ShaderProgram() {
  if (id_) glDeleteProgram(id_);
}

namespace {
std::shared_ptr<const ShaderProgram> timed_build(const ProgramSource& source, double& ms) {
  glFinish();
  const auto t0 = std::chrono::steady_clock::now();
  auto program = std::make_shared<const ShaderProgram>(source);
  glFinish();  // llvmpipe may compile lazily: the first use would pay what this misses
  ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return program;
}
}  // namespace

ProgramCache::Lookup ProgramCache::get(const std::string& vert_path, const std::string& frag_path, const ShaderDefines& defines) {
  ProgramSource source = program_source(vert_path, frag_path, defines);
  std::string key = source.vert + '\0' + source.frag;
  Lookup out;
  auto it = programs_.find(key);
  if (it != programs_.end()) {
    out.program = it->second, out.hit = true;
    return out;
  }
  out.program = timed_build(source, out.compile_ms);
  programs_.emplace(std::move(key), out.program);
  return out;
}

ProgramCache::Lookup build_program(ProgramCache* cache, const std::string& vert_path, const std::string& frag_path,
                                   const ShaderDefines& defines) {
  if (cache) return cache->get(vert_path, frag_path, defines);
  ProgramCache::Lookup out;
  out.program = timed_build(program_source(vert_path, frag_path, defines), out.compile_ms);
  return out;
}

}  // namespace shadebench
