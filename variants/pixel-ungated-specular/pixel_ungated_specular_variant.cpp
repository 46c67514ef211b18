// pixel-ungated-specular: pixel with specular added where N.L <= 0 too, as the lecture's pixel shader does. One define on pixel's shaders (variants/common/lighting.glsl, pixel.frag),
// so that it differs from its exact sibling `pixel` in that one thing (docs/design.md, Approximations).
#include "variants/common/program_variant.h"

namespace shadebench {
std::unique_ptr<Variant> make_pixel_ungated_specular_variant() {
  return std::make_unique<ProgramVariant>("variants/pixel/pixel.vert", "variants/pixel/pixel.frag", kUsePosition | kUseNormal | kUseObject, ShaderDefines{{"UNGATED_SPECULAR", "1"}});
}
}  // namespace shadebench
