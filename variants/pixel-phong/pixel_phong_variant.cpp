// pixel-phong: pixel with the lecture's Phong specular (R.E, R = reflect(-L, N)) instead of Blinn-Phong's N.H, at the same exponent. One define on pixel's shaders (variants/common/lighting.glsl, pixel.frag),
// so that it differs from its exact sibling `pixel` in that one thing (docs/design.md, Approximations).
#include "variants/common/program_variant.h"

namespace shadebench {
std::unique_ptr<Variant> make_pixel_phong_variant() {
  return std::make_unique<ProgramVariant>("variants/pixel/pixel.vert", "variants/pixel/pixel.frag", kUsePosition | kUseNormal | kUseObject, ShaderDefines{{"SPECULAR_PHONG", "1"}});
}
}  // namespace shadebench
