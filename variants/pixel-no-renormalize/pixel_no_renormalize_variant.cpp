// pixel-no-renormalize: pixel with the interpolated normal used without normalize(). One define on pixel's shaders (variants/common/lighting.glsl, pixel.frag),
// so that it differs from its exact sibling `pixel` in that one thing (docs/design.md, Approximations).
#include "variants/common/program_variant.h"

namespace shadebench {
std::unique_ptr<Variant> make_pixel_no_renormalize_variant() {
  return std::make_unique<ProgramVariant>("variants/pixel/pixel.vert", "variants/pixel/pixel.frag", kUsePosition | kUseNormal | kUseObject, ShaderDefines{{"NO_RENORMALIZE", "1"}});
}
}  // namespace shadebench
