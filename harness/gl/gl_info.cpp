#include "harness/gl/gl_info.h"

#include <algorithm>
#include <cstdio>

#include <glad/gl.h>

namespace shadebench {
namespace {
std::string gl_string(GLenum e) {
  const GLubyte* s = glGetString(e);
  return s ? reinterpret_cast<const char*>(s) : "";
}
}  // namespace

int GlInfo::max_framebuffer_size() const {
  return std::min({max_texture_size, max_renderbuffer_size, max_viewport_dims[0], max_viewport_dims[1]});
}

GlInfo query_gl_info() {
  GlInfo info;
  info.vendor = gl_string(GL_VENDOR);
  info.renderer = gl_string(GL_RENDERER);
  info.version = gl_string(GL_VERSION);
  info.glsl_version = gl_string(GL_SHADING_LANGUAGE_VERSION);
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &info.max_texture_size);
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &info.max_renderbuffer_size);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, info.max_viewport_dims);
  glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &info.max_array_texture_layers);
  GLint64 v = 0;
  glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &v);
  info.max_ssbo_block_bytes = v;
  glGetInteger64v(GL_MAX_UNIFORM_BLOCK_SIZE, &v);
  info.max_ubo_block_bytes = v;
  GLint bits = 0;
  glGetQueryiv(GL_TIME_ELAPSED, GL_QUERY_COUNTER_BITS, &bits);
  info.timer_query_bits = bits;
  std::string r = info.renderer;
  std::transform(r.begin(), r.end(), r.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* soft : {"llvmpipe", "softpipe", "swrast", "software", "lavapipe", "swiftshader"})
    info.software_rasteriser = info.software_rasteriser || r.find(soft) != std::string::npos;
  while (glGetError() != GL_NO_ERROR) {}
  return info;
}

std::string gl_errors() {
  std::string errors;
  for (GLenum e; (e = glGetError()) != GL_NO_ERROR;) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%s0x%04x", errors.empty() ? "" : ",", e);
    errors += buf;
  }
  return errors;
}

}  // namespace shadebench
