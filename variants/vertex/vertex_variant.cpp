#include "variants/common/program_variant.h"

namespace shadebench {
std::unique_ptr<Variant> make_vertex_variant() {
  return std::make_unique<ProgramVariant>("variants/vertex/vertex.vert", "variants/common/interpolated_color.frag",
                                          kUsePosition | kUseNormal | kUseObject);
}
}  // namespace shadebench
