#pragma once
// A bake's identity and its bytes, for the run's bake cache (harness/core/blob_cache.h): baked once
// per (surfaces, charts, materials, lights, G, d_min, texels), in memory for the run and on disk.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "variants/lightmap/lightmap_baker.h"

namespace shadebench {

// Everything the chart baker reads: the exact surfaces and charts, Ma and Md, G, d_min, the eye (the
// bake's frame), every light but its Ls (the bake holds no specular), the texels per side and the
// baker's version. A changed light changes the key.
uint64_t bake_key(const Scene& scene, const std::vector<Light>& lights, int texels_per_side);
std::string serialize_lightmap(const BakedLightmap& map);
// Empty when the bytes are not a whole lightmap (a size that does not add up).
std::optional<BakedLightmap> deserialize_lightmap(const std::string& bytes);

}  // namespace shadebench
