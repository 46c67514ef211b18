#include "harness/core/gl_choices.h"

#include "harness/core/input_error.h"

namespace shadebench {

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

ClockMode parse_clock_mode(const std::string& name) {
  if (name == "auto") return ClockMode::Auto;
  if (name == "wall") return ClockMode::Wall;
  if (name == "gpu") return ClockMode::Gpu;
  throw InputError("--clock: unknown clock '" + name + "' (known: auto, wall, gpu)");
}

std::string to_string(ClockKind k) { return k == ClockKind::Wall ? "wall" : "gpu"; }

ClockKind resolve_clock(ClockMode mode, bool software_rasteriser) {
  if (mode == ClockMode::Wall) return ClockKind::Wall;
  if (mode == ClockMode::Gpu) return ClockKind::Gpu;
  return software_rasteriser ? ClockKind::Wall : ClockKind::Gpu;
}

std::string to_string(ColorFormat f) {
  switch (f) {
    case ColorFormat::Rgba8: return "rgba8";
    case ColorFormat::Rgba16f: return "rgba16f";
    case ColorFormat::Rgba32f: return "rgba32f";
  }
  return "?";
}

ColorFormat parse_color_format(const std::string& name) {
  if (name == "rgba8") return ColorFormat::Rgba8;
  if (name == "rgba16f") return ColorFormat::Rgba16f;
  if (name == "rgba32f") return ColorFormat::Rgba32f;
  throw InputError("--color-format: unknown format '" + name + "' (known: rgba8, rgba16f, rgba32f)");
}

std::string to_string(DrawPath p) { return p == DrawPath::Arrays ? "arrays" : "elements"; }

DrawPath parse_draw_path(const std::string& name) {
  if (name == "arrays") return DrawPath::Arrays;
  if (name == "elements") return DrawPath::Elements;
  throw InputError("--draw: unknown draw path '" + name + "' (known: auto, arrays, elements)");
}

std::string to_string(Specialization s) { return s == Specialization::Uniform ? "uniform" : "constant"; }

Specialization parse_specialization(const std::string& name) {
  if (name == "uniform") return Specialization::Uniform;
  if (name == "constant") return Specialization::Constant;
  throw InputError("--specialize: unknown specialisation '" + name + "' (known: uniform, constant)");
}

}  // namespace shadebench
