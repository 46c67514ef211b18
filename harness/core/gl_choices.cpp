#include "harness/core/gl_choices.h"

#include <cstddef>

#include "harness/core/input_error.h"

namespace shadebench {
namespace {
// Each choice's names, one table each: to_string, parse and the refusal's list of names come from it.
template <class T>
struct Named {
  T value;
  const char* name;
};
constexpr Named<Backend> kBackends[] = {{Backend::Egl, "egl"}, {Backend::OsMesa, "osmesa"}, {Backend::Glfw, "glfw"}};
constexpr Named<ClockMode> kClockModes[] = {{ClockMode::Auto, "auto"}, {ClockMode::Wall, "wall"}, {ClockMode::Gpu, "gpu"}};
constexpr Named<ClockKind> kClockKinds[] = {{ClockKind::Wall, "wall"}, {ClockKind::Gpu, "gpu"}};
constexpr Named<ColorFormat> kColorFormats[] = {
    {ColorFormat::Rgba8, "rgba8"}, {ColorFormat::Rgba16f, "rgba16f"}, {ColorFormat::Rgba32f, "rgba32f"}};
constexpr Named<DrawPath> kDrawPaths[] = {{DrawPath::Arrays, "arrays"}, {DrawPath::Elements, "elements"}};
constexpr Named<Specialization> kSpecializations[] = {{Specialization::Uniform, "uniform"}, {Specialization::Constant, "constant"}};

template <class T, size_t N>
std::string name_of(const Named<T> (&table)[N], T value) {
  for (const auto& n : table)
    if (n.value == value) return n.name;
  return "?";
}

// `also`: a name the option takes beside the table's (--draw's auto, which the sweep resolves).
template <class T, size_t N>
T parse_named(const Named<T> (&table)[N], const std::string& name, const char* option, const char* what, const char* also = nullptr) {
  std::string known = also ? also : "";
  for (const auto& n : table) {
    if (name == n.name) return n.value;
    known += (known.empty() ? "" : ", ") + std::string(n.name);
  }
  throw InputError(std::string(option) + ": unknown " + what + " '" + name + "' (known: " + known + ")");
}
}  // namespace

std::string to_string(Backend b) { return name_of(kBackends, b); }
Backend parse_backend(const std::string& name) { return parse_named(kBackends, name, "--backend", "backend"); }
ClockMode parse_clock_mode(const std::string& name) { return parse_named(kClockModes, name, "--clock", "clock"); }
std::string to_string(ClockKind k) { return name_of(kClockKinds, k); }
std::string to_string(ColorFormat f) { return name_of(kColorFormats, f); }
ColorFormat parse_color_format(const std::string& name) { return parse_named(kColorFormats, name, "--color-format", "format"); }
std::string to_string(DrawPath p) { return name_of(kDrawPaths, p); }
DrawPath parse_draw_path(const std::string& name) { return parse_named(kDrawPaths, name, "--draw", "draw path", "auto"); }
std::string to_string(Specialization s) { return name_of(kSpecializations, s); }
Specialization parse_specialization(const std::string& name) {
  return parse_named(kSpecializations, name, "--specialize", "specialisation");
}

ClockKind resolve_clock(ClockMode mode, bool software_rasteriser) {
  if (mode == ClockMode::Wall) return ClockKind::Wall;
  if (mode == ClockMode::Gpu) return ClockKind::Gpu;
  return software_rasteriser ? ClockKind::Wall : ClockKind::Gpu;
}

}  // namespace shadebench
