#pragma once
// A bake's identity and its bytes, for the run's bake cache (harness/core/blob_cache.h): baked once
// per (geometry, charts, materials, lights, density, shadows), in memory for the run and on disk.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "variants/lightmap/lightmap_baker.h"

namespace shadebench {

// Everything the atlas baker reads: the exact surfaces, the meshes' triangles and chart coordinates
// (they decide the texels covered), a mesh's positions and normals, Ma and Md, G, d_min, the eye (the
// bake's frame), every light but its Ls (the bake holds no specular), the density, the shadows and
// the baker's version. A changed light changes the key.
uint64_t bake_key(const Scene& scene, const std::vector<Light>& lights, double density);
std::string serialize_lightmap(const BakedLightmap& map);
// Empty when the bytes are not a whole lightmap (sizes that do not add up).
std::optional<BakedLightmap> deserialize_lightmap(const std::string& bytes);

}  // namespace shadebench
