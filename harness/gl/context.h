#pragma once
// GL contexts: EGL surfaceless (default, no display), OSMesa, or a GLFW window (needs an X display).
// Every backend renders into offscreen framebuffers (render_target.h); the context only makes GL current.
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness/core/gl_choices.h"

namespace shadebench {

// A backend that cannot start: the message says why and what to try.
class ContextError : public std::runtime_error {
 public:
  explicit ContextError(const std::string& m) : std::runtime_error(m) {}
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual Backend backend() const = 0;
  // Makes this context current and (re)loads the GL entry points through its own getProcAddress.
  virtual void make_current() = 0;
  int major_version() const { return major_; }
  int minor_version() const { return minor_; }

 protected:
  int major_ = 0, minor_ = 0;
};

// Every shader is GLSL 4.50, so every context is OpenGL 4.5 core: nothing older will do.
constexpr int kGlMajor = 4, kGlMinor = 5;

// An OpenGL 4.5 core-profile context. Throws ContextError.
std::unique_ptr<GlContext> create_context(Backend backend);

}  // namespace shadebench
