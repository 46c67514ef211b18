#pragma once
// A bake's identity, and the bake as the GPU takes it, which is also what the run's bake cache keeps
// (harness/core/blob_cache.h): baked once per (geometry, charts, materials, lights, density, shadows),
// in memory for the run and on disk. A hit is uploaded from the cached bytes as they are.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "harness/core/blob_cache.h"
#include "variants/lightmap/lightmap_baker.h"

namespace shadebench {

// Everything the atlas baker reads: the exact surfaces, the meshes' triangles and chart coordinates
// (they decide the texels covered), a mesh's positions and normals, Ma and Md, G, d_min, the eye (the
// bake's frame), every light but its Ls (the bake holds no specular), the density, the shadows and
// the baker's version. A changed light changes the key.
uint64_t bake_key(const Scene& scene, const std::vector<Light>& lights, double density);

// Views into packed bytes: per page its scale (RGBA16F overflows past 65504 and flushes below 6e-8, so
// a scene lit at 1e6 or 1e-6 is stored divided by a scale that puts the page's largest value at 2^15),
// the texels' RGB divided by their page's scale, and every vertex's (s, t, page), object after object.
struct LightmapView {
  int width = 0, height = 0, pages = 0;
  double density = 0.0;  // as built
  size_t covered_texels = 0, shadow_rays = 0;
  const float* scales = nullptr;  // pages
  const float* rgb = nullptr;     // pages * height * width * 3
  const glm::vec3* coordinates = nullptr;
  size_t coordinate_count = 0;
  double utilization() const;
};
std::shared_ptr<const Blob> pack_lightmap(const BakedLightmap& map);
// Empty when the bytes are not a whole packed lightmap (sizes that do not add up).
std::optional<LightmapView> view_lightmap(const Blob& bytes);

}  // namespace shadebench
