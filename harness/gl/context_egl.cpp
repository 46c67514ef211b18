// EGL on the surfaceless platform (Mesa): a GL core context made current with no surface.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <glad/gl.h>

#include "harness/gl/context.h"

namespace shadebench {
namespace {

std::string egl_error_name(EGLint e) {
  switch (e) {
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: return "EGL error " + std::to_string(e);
  }
}

class EglContext : public GlContext {
 public:
  EglContext() {
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_platform_display) display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY) display_ = eglGetDisplay(EGL_DEFAULT_DISPLAY);  // e.g. NVIDIA's EGL
    EGLint major = 0, minor = 0;
    if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, &major, &minor))
      throw ContextError("egl: cannot initialise an EGL display (" + egl_error_name(eglGetError()) +
                         "); install libegl-mesa0 and libgl1-mesa-dri, or try --backend osmesa");
    if (!eglBindAPI(EGL_OPENGL_API)) throw ContextError("egl: the EGL implementation has no desktop OpenGL; try --backend osmesa");
    const EGLint attribs[] = {
        EGL_CONTEXT_MAJOR_VERSION,           kGlMajor, EGL_CONTEXT_MINOR_VERSION, kGlMinor, EGL_CONTEXT_OPENGL_PROFILE_MASK,
        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    major_ = kGlMajor, minor_ = kGlMinor;
    if (context_ == EGL_NO_CONTEXT)
      throw ContextError("egl: no OpenGL 4.5 core context (" + egl_error_name(eglGetError()) + "); try --backend osmesa");
    make_current();
  }
  ~EglContext() override {
    if (display_ != EGL_NO_DISPLAY) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
      eglTerminate(display_);
    }
  }
  Backend backend() const override { return Backend::Egl; }
  void make_current() override {
    // Release first: if another API (OSMesa) took the thread's GL dispatch since, EGL would otherwise
    // see its context as still current and not rebind it.
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw ContextError("egl: cannot make the context current without a surface (" + egl_error_name(eglGetError()) +
                         "); try --backend osmesa");
    if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(eglGetProcAddress))) throw ContextError("egl: cannot load the GL entry points");
  }

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};
}  // namespace

std::unique_ptr<GlContext> create_egl_context() { return std::make_unique<EglContext>(); }

}  // namespace shadebench
