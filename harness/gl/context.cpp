#include "harness/gl/context.h"

#include "harness/core/input_error.h"

namespace shadebench {

std::unique_ptr<GlContext> create_egl_context();
std::unique_ptr<GlContext> create_osmesa_context();
std::unique_ptr<GlContext> create_glfw_context();

std::unique_ptr<GlContext> create_context(Backend backend) {
  switch (backend) {
    case Backend::Egl: return create_egl_context();
    case Backend::OsMesa: return create_osmesa_context();
    case Backend::Glfw: return create_glfw_context();
  }
  throw ContextError("unknown backend");
}

}  // namespace shadebench
