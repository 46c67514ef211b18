// OSMesa: Mesa's off-screen context. It needs a client buffer to be current; we render into FBOs, so a
// 16x16 one suffices. Entry points come from OSMesaGetProcAddress (libepoxy crashes here).
#include <glad/gl.h>  // first, in a block of its own: glad refuses to follow another GL header

#include <GL/osmesa.h>

#include <vector>

#include "harness/gl/context.h"

namespace shadebench {
namespace {
class OsMesaContext : public GlContext {
 public:
  OsMesaContext() : buffer_(16 * 16 * 4) {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           kGlMajor,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           kGlMinor,
                           0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    major_ = kGlMajor, minor_ = kGlMinor;
    if (!context_) throw ContextError("osmesa: no OpenGL 4.5 core context; install libosmesa6, or try --backend egl");
    make_current();
  }
  ~OsMesaContext() override {
    if (context_) OSMesaDestroyContext(context_);
  }
  Backend backend() const override { return Backend::OsMesa; }
  void make_current() override {
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, 16, 16))
      throw ContextError("osmesa: cannot make the context current");
    if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(OSMesaGetProcAddress))) throw ContextError("osmesa: cannot load the GL entry points");
  }

 private:
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> buffer_;
};
}  // namespace

std::unique_ptr<GlContext> create_osmesa_context() { return std::make_unique<OsMesaContext>(); }

}  // namespace shadebench
