#pragma once
// Lightmap baking behind one interface, so that the variant does not depend on how charts are made or
// baked. The atlas baker bakes every chart of a scene's atlas (variants/lightmap/atlas.h).
#include <memory>
#include <string>
#include <vector>

#include "scenes/scene.h"

namespace shadebench {

struct BakedLightmap {
  int width = 0, height = 0, pages = 0;  // every page's size, and how many
  double density = 0.0;                  // texels per world unit, as built (lower than asked where pages ran out)
  std::vector<float> rgba;               // pages * height * width * 4, page-major, row 0 = t = 0; alpha 1
  // Per texel: 1 baked, 2 a ring texel filled by dilation, 0 empty (no chart's).
  std::vector<uint8_t> coverage;
  // Per vertex of every object, object after object: its lightmap coordinate (s, t, page).
  std::vector<glm::vec3> coordinates;
  size_t covered_texels = 0;   // texels some triangle touches
  size_t shadow_rays = 0;      // cast by the bake (0 without shadows)
  double utilization() const;  // covered texels over the pages' texels (xatlas's definition)
};

class LightmapBaker {
 public:
  virtual ~LightmapBaker() = default;
  // Empty when every object can be baked, else why not.
  virtual std::string unsupported_reason(const Scene& scene) const = 0;
  virtual BakedLightmap bake(const Scene& scene, const std::vector<Light>& lights) const = 0;
};

// Bakes G Ma + sum att (La Ma + Ld Md max(N.L, 0)) at one sample per covered texel of the scene's atlas
// at `density` texels per world unit: on the exact analytic surface where the object has one, else on
// the interpolated mesh; with the scene's shadows, one shadow ray per light and texel (a shadowed
// light keeps its ambient term). Double precision, all cores; then each chart's ring is filled
// by dilation from its covered texels.
std::unique_ptr<LightmapBaker> make_atlas_baker(double density);

struct Atlas;
struct AtlasChart;
// Fills chart `c`'s ring in `out` (coverage 2) from its covered texels (coverage 1), one texel deep a
// pass: an empty texel of its footprint next to filled ones takes the mean of what each such neighbour
// n predicts for it: the line through n and the texel beyond n (2 v(n) - v(beyond), at least 0) where
// that one is filled too, else v(n).
void fill_ring(const Atlas& atlas, const AtlasChart& c, BakedLightmap& out);

}  // namespace shadebench
