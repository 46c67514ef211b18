// vertex-phong-matched: vertex-phong at the Phong exponent that matches each material's Blinn-Phong
// highlight (variants/common/matched_phong.h); sibling `vertex` (docs/design.md, Approximations).
#include "variants/common/matched_phong.h"

namespace shadebench {
std::unique_ptr<Variant> make_vertex_phong_matched_variant() {
  return std::make_unique<MatchedPhongVariant>("variants/vertex/vertex.vert", "variants/common/interpolated_color.frag",
                                               kUsePosition | kUseNormal | kUseObject, ShaderDefines{{"SPECULAR_PHONG", "1"}});
}
}  // namespace shadebench
