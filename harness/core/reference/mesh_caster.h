#pragma once
// Ray casting of the scene's meshes (objects without an analytic surface) with Embree, the standard CPU
// ray caster. Embree intersects in float, in a frame around a given origin (the eye); the hit point and
// the interpolated vertex normal are then recomputed in double from the triangle's vertices and
// barycentrics.
#include <glm/glm.hpp>

#include "scenes/scene.h"

namespace shadebench {

struct MeshHit {
  int object = -1;
  double t = 0.0;
  glm::dvec3 p, n;  // world position; unit interpolated normal (the face normal where it has none)
  glm::dvec2 uv{0.0};
  int triangle = -1;
  glm::dvec3 barycentric{0.0};  // of the triangle's three corners
};

// Trap rule (docs/design.md, Conventions): an interpolated normal shorter than this is no direction;
// the face normal, turned towards the viewer, stands in.
constexpr double kMinInterpolatedNormalLength = 1e-3;

class MeshCaster {
 public:
  // Vertices are given to Embree (float) relative to `frame_origin`; `all_objects`: also the objects
  // that have an analytic surface. Throws std::runtime_error if Embree cannot start.
  MeshCaster(const Scene& scene, const glm::dvec3& frame_origin, bool all_objects = false);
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
