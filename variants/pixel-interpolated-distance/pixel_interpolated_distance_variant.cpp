// pixel-interpolated-distance: pixel with each light's distance computed per vertex and interpolated, the
// attenuation per fragment from it, as the lecture suggests; L stays exact. One define on pixel's
// shaders (variants/common/lighting.glsl, pixel.vert, pixel.frag); sibling `pixel`.
#include "variants/common/program_variant.h"

namespace shadebench {
namespace {
class PixelInterpolatedDistanceVariant : public ProgramVariant {
 public:
  PixelInterpolatedDistanceVariant()
      : ProgramVariant("variants/pixel/pixel.vert", "variants/pixel/pixel.frag", kUsePosition | kUseNormal | kUseObject,
                       ShaderDefines{{"INTERPOLATED_DISTANCE", "1"}}) {}
  // Four distances to a vector, beside the position, normal, texture coordinates and object index.
  std::string unsupported_reason(const Scene&, size_t lights) const override { return varying_budget_reason(lights, 0.25, 4); }
};
}  // namespace

std::unique_ptr<Variant> make_pixel_interpolated_distance_variant() { return std::make_unique<PixelInterpolatedDistanceVariant>(); }
}  // namespace shadebench
