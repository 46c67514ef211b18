// pixel-phong-matched: pixel-phong at the Phong exponent that matches each material's Blinn-Phong
// highlight (variants/common/matched_phong.h); sibling `pixel` (docs/design.md, Approximations).
#include "variants/common/matched_phong.h"

namespace shadebench {
std::unique_ptr<Variant> make_pixel_phong_matched_variant() {
  return std::make_unique<MatchedPhongVariant>("variants/pixel/pixel.vert", "variants/pixel/pixel.frag",
                                               kUsePosition | kUseNormal | kUseObject, ShaderDefines{{"SPECULAR_PHONG", "1"}});
}
}  // namespace shadebench
