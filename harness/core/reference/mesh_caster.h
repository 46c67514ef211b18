#pragma once
// Ray casting of the scene's meshes (objects without an analytic surface) with Embree, the standard CPU
// ray caster. Embree intersects in float; the hit point and the interpolated vertex normal are then
// recomputed in double from the triangle's vertices and barycentrics.
#include <glm/glm.hpp>

#include "scenes/scene.h"

namespace shadebench {

struct MeshHit {
  int object = -1;
  double t = 0.0;
  glm::dvec3 p, n;
  glm::dvec2 uv{0.0};
};

class MeshCaster {
 public:
  explicit MeshCaster(const Scene& scene);  // throws std::runtime_error if Embree cannot start
  ~MeshCaster();
  MeshCaster(const MeshCaster&) = delete;
  MeshCaster& operator=(const MeshCaster&) = delete;
  // Nearest front-facing hit (back faces are skipped where the scene culls them, as GL does) before t_max.
  MeshHit cast(const glm::dvec3& origin, const glm::dvec3& direction, double t_max) const;
  struct Impl;  // Embree state (public only so that its filter callback can name it)

 private:
  Impl* impl_;
};

}  // namespace shadebench
