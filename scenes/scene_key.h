#pragma once
// One builder for the cache keys of what is computed from a scene (the reference, the lightmap's
// bake): each key says which parts of the scene its result reads, and the builder hashes exactly
// those, field by field, in one place.
#include <vector>

#include "harness/core/content_hash.h"
#include "scenes/scene.h"

namespace shadebench {

struct SceneKeyParts {
  bool view = true;      // the camera's target, up and field of view (the eye's position always: the frame)
  bool specular = true;  // Ms, s and each light's Ls
  bool albedo = true;    // the albedo textures, each material's path, a rectangle's albedo scale, the uvs it uses
  bool charts = false;   // the triangles, chart coordinates and chart boxes (which texels a bake covers)
  bool meshes = false;   // every mesh's positions, normals and triangles, also where an exact surface stands in
};

// Hashes G, d_min, the back-face culling, the shadows, the camera, every light and every object (its
// origin, material, exact surface, and its mesh where no exact surface stands in or `parts.meshes`).
void add_scene(ContentHash& h, const Scene& scene, const std::vector<Light>& lights, const SceneKeyParts& parts);

}  // namespace shadebench
