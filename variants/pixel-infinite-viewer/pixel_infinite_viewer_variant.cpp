// pixel-infinite-viewer: pixel with E the constant view axis ((0, 0, 1) in eye space), as the fixed-function half vector assumes. One define on pixel's shaders (variants/common/lighting.glsl, pixel.frag),
// so that it differs from its exact sibling `pixel` in that one thing (docs/design.md, Approximations).
#include "variants/common/program_variant.h"

namespace shadebench {
std::unique_ptr<Variant> make_pixel_infinite_viewer_variant() {
  return std::make_unique<ProgramVariant>("variants/pixel/pixel.vert", "variants/pixel/pixel.frag", kUsePosition | kUseNormal | kUseObject, ShaderDefines{{"INFINITE_VIEWER", "1"}});
}
}  // namespace shadebench
