// vertex-phong: vertex with the lecture's Phong specular (R.E, R = reflect(-L, N)) instead of Blinn-Phong's N.H, at the same exponent. One define on vertex's shaders (variants/common/lighting.glsl, interpolated_color.frag),
// so that it differs from its exact sibling `vertex` in that one thing (docs/design.md, Approximations).
#include "variants/common/program_variant.h"

namespace shadebench {
std::unique_ptr<Variant> make_vertex_phong_variant() {
  return std::make_unique<ProgramVariant>("variants/vertex/vertex.vert", "variants/common/interpolated_color.frag", kUsePosition | kUseNormal | kUseObject, ShaderDefines{{"SPECULAR_PHONG", "1"}});
}
}  // namespace shadebench
