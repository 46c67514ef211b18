#include "variants/common/program_variant.h"

namespace shadebench {
std::unique_ptr<Variant> make_pixel_variant() {
  return std::make_unique<ProgramVariant>("variants/pixel/pixel.vert", "variants/pixel/pixel.frag",
                                          kUsePosition | kUseNormal | kUseObject);
}
}  // namespace shadebench
