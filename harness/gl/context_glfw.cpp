// GLFW: a (hidden) window's context; GLFW 3.3 has no headless platform, so this needs an X display
// (xvfb-run -a provides one). Rendering still goes into offscreen framebuffers of the requested size.
#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <string>

#include "harness/gl/context.h"

namespace shadebench {
namespace {
std::string last_glfw_error() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "unknown error";
}

class GlfwContext : public GlContext {
 public:
  GlfwContext() {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display) throw ContextError("glfw: no X display (DISPLAY is not set); use --backend egl, or run under xvfb-run -a");
    if (!glfwInit()) throw ContextError("glfw: cannot initialise (" + last_glfw_error() + "); use --backend egl, or run under xvfb-run -a");
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, kGlMajor);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, kGlMinor);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    window_ = glfwCreateWindow(64, 64, "shadebench", nullptr, nullptr);
    major_ = kGlMajor, minor_ = kGlMinor;
    if (!window_) {
      std::string why = last_glfw_error();
      glfwTerminate();
      throw ContextError("glfw: no OpenGL 4.5 core context (" + why + "); use --backend egl");
    }
    make_current();
    glfwSwapInterval(0);  // never wait for vsync
  }
  ~GlfwContext() override {
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
  }
  Backend backend() const override { return Backend::Glfw; }
  void make_current() override {
    glfwMakeContextCurrent(window_);
    if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress))) throw ContextError("glfw: cannot load the GL entry points");
  }

 private:
  GLFWwindow* window_ = nullptr;
};
}  // namespace

std::unique_ptr<GlContext> create_glfw_context() { return std::make_unique<GlfwContext>(); }

}  // namespace shadebench
