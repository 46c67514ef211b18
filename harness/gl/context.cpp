#include "harness/gl/context.h"

#include "harness/core/input_error.h"

namespace shadebench {

std::unique_ptr<GlContext> create_egl_context();
std::unique_ptr<GlContext> create_osmesa_context();
std::unique_ptr<GlContext> create_glfw_context();

std::string to_string(Backend b) {
  switch (b) {
    case Backend::Egl: return "egl";
    case Backend::OsMesa: return "osmesa";
    case Backend::Glfw: return "glfw";
  }
  return "?";
}

Backend parse_backend(const std::string& name) {
  if (name == "egl") return Backend::Egl;
  if (name == "osmesa") return Backend::OsMesa;
  if (name == "glfw") return Backend::Glfw;
  throw InputError("--backend: unknown backend '" + name + "' (known: egl, osmesa, glfw)");
}

std::unique_ptr<GlContext> create_context(Backend backend) {
  switch (backend) {
    case Backend::Egl: return create_egl_context();
    case Backend::OsMesa: return create_osmesa_context();
    case Backend::Glfw: return create_glfw_context();
  }
  throw ContextError("unknown backend");
}

}  // namespace shadebench
