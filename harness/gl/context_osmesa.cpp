// OSMesa: Mesa's off-screen context. It needs a client buffer to be current; we render into FBOs, so a
// 16x16 one suffices. Entry points come from OSMesaGetProcAddress (libepoxy crashes here).
#include <glad/gl.h>  // first, in a block of its own: glad refuses to follow another GL header

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <mutex>
#include <string>
#include <vector>

#include "harness/gl/context.h"

namespace shadebench {
namespace {
// libOSMesa links the whole of Mesa and LLVM: it is loaded when an OSMesa context is asked for, so
// that a process that never draws through it (compare, merge, a run on EGL) does not map them
// (docs/machine.md: 0.04 s of every process).
struct OsMesaApi {
  decltype(&OSMesaCreateContextAttribs) create = nullptr;
  decltype(&OSMesaDestroyContext) destroy = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
};

const OsMesaApi& osmesa() {
  static OsMesaApi api;
  static std::string failure;
  static std::once_flag once;
  std::call_once(once, [] {
    void* lib = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
      failure = dlerror();
      return;
    }
    api.create = reinterpret_cast<decltype(api.create)>(dlsym(lib, "OSMesaCreateContextAttribs"));
    api.destroy = reinterpret_cast<decltype(api.destroy)>(dlsym(lib, "OSMesaDestroyContext"));
    api.make_current = reinterpret_cast<decltype(api.make_current)>(dlsym(lib, "OSMesaMakeCurrent"));
    api.get_proc_address = reinterpret_cast<decltype(api.get_proc_address)>(dlsym(lib, "OSMesaGetProcAddress"));
    if (!api.create || !api.destroy || !api.make_current || !api.get_proc_address) failure = "libOSMesa.so.8 lacks an entry point";
  });
  if (!failure.empty()) throw ContextError("osmesa: cannot load libOSMesa (" + failure + "); install libosmesa6, or try --backend egl");
  return api;
}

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
    context_ = osmesa().create(attribs, nullptr);
    major_ = kGlMajor, minor_ = kGlMinor;
    if (!context_) throw ContextError("osmesa: no OpenGL 4.5 core context; install libosmesa6, or try --backend egl");
    make_current();
  }
  ~OsMesaContext() override {
    if (context_) osmesa().destroy(context_);
  }
  Backend backend() const override { return Backend::OsMesa; }
  void make_current() override {
    if (!osmesa().make_current(context_, buffer_.data(), GL_UNSIGNED_BYTE, 16, 16))
      throw ContextError("osmesa: cannot make the context current");
    if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(osmesa().get_proc_address)))
      throw ContextError("osmesa: cannot load the GL entry points");
  }

 private:
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> buffer_;
};
}  // namespace

std::unique_ptr<GlContext> create_osmesa_context() { return std::make_unique<OsMesaContext>(); }

}  // namespace shadebench
