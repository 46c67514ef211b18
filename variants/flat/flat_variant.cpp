// flat: pixel with one normal per face (the triangle's own), evaluated per fragment. One define on pixel's shaders (variants/common/lighting.glsl, pixel.frag),
// so that it differs from its exact sibling `pixel` in that one thing (docs/design.md, Approximations).
#include "variants/common/program_variant.h"

namespace shadebench {
std::unique_ptr<Variant> make_flat_variant() {
  return std::make_unique<ProgramVariant>("variants/pixel/pixel.vert", "variants/pixel/pixel.frag", kUsePosition | kUseNormal | kUseObject, ShaderDefines{{"FLAT_NORMALS", "1"}});
}
}  // namespace shadebench
