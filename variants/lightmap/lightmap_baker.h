#pragma once
// Lightmap baking behind one interface, so that the atlas and the baker can grow (a later issue) without
// touching the variant. A baker turns a scene into one RGB chart per object.
#include <memory>
#include <string>
#include <vector>

#include "scenes/scene.h"

namespace shadebench {

struct BakedLightmap {
  int texels_u = 0, texels_v = 0;     // size of every layer
  int layers = 0;                     // one per object
  std::vector<float> rgba;            // layers * texels_v * texels_u * 4, layer-major, row 0 = chart v = 0
  // Per object: texture coordinate = chart_uv * scale + offset (maps chart [0,1] onto texel centres).
  std::vector<glm::vec4> chart_transform;  // xy = scale, zw = offset
};

class LightmapBaker {
 public:
  virtual ~LightmapBaker() = default;
  // Empty when every object can be baked, else why not.
  virtual std::string unsupported_reason(const Scene& scene) const = 0;
  virtual BakedLightmap bake(const Scene& scene, const std::vector<Light>& lights) const = 0;
};

// Bakes G Ma + sum att (La Ma + Ld Md max(N.L, 0)) at the texel centres of each object's chart, on the
// exact analytic surface (latitude-longitude charts for spheres, planar charts for rectangles), in
// double precision, on all cores.
std::unique_ptr<LightmapBaker> make_chart_baker(int texels_per_side);

}  // namespace shadebench
