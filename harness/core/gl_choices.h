#pragma once
// The choices a run makes of the GL layer, named without GL: the backend, the clock, the colour format,
// the draw path, the specialisation, the vertex attributes a program reads and its defines. The GL
// layer implements them (harness/gl/); the options, the plan and the variants' catalogue only name
// them, so that parsing and planning build and are fuzzed without a GL library (tests/fuzz/).
#include <string>
#include <utility>
#include <vector>

namespace shadebench {

enum class Backend { Egl, OsMesa, Glfw };
std::string to_string(Backend b);
Backend parse_backend(const std::string& name);  // throws InputError

// Which clock a frame time comes from (harness/gl/frame_clock.h).
enum class ClockMode { Auto, Wall, Gpu };
enum class ClockKind { Wall, Gpu };
ClockMode parse_clock_mode(const std::string& name);  // throws InputError
std::string to_string(ClockKind k);
ClockKind resolve_clock(ClockMode mode, bool software_rasteriser);

enum class ColorFormat { Rgba8, Rgba16f, Rgba32f };
std::string to_string(ColorFormat f);
ColorFormat parse_color_format(const std::string& name);  // throws InputError

enum class DrawPath { Arrays, Elements };
std::string to_string(DrawPath p);
DrawPath parse_draw_path(const std::string& name);  // throws InputError

// How a program gets the scene's static values (docs/design.md, Specialisation): `uniform` reads lights
// and materials from buffers, its defines carrying counts and feature flags only; `constant` folds
// their values into the program as constants (glmark2's way), one program per light set.
enum class Specialization { Uniform, Constant };
std::string to_string(Specialization s);
Specialization parse_specialization(const std::string& name);  // throws InputError

// Vertex attribute locations, as the vertex shaders declare them.
enum Attribute : unsigned { kPosition = 0, kNormal = 1, kUv = 2, kChartUv = 3, kObject = 4 };
enum AttributeMask : unsigned {
  kUsePosition = 1u << kPosition,
  kUseNormal = 1u << kNormal,
  kUseUv = 1u << kUv,
  kUseChartUv = 1u << kChartUv,
  kUseObject = 1u << kObject,
};

// A program's preprocessor defines, name and value, in order.
using ShaderDefines = std::vector<std::pair<std::string, std::string>>;

// The lightmap variants' default texel density (texels per world unit).
constexpr double kDefaultLightmapDensity = 16.0;

}  // namespace shadebench
