#pragma once
// Primary rays of the reference: the camera's rays through image points, and their nearest hits on the
// exact analytic surfaces or on the meshes themselves (MeshCaster), in double precision.
#include <limits>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "harness/core/reference/mesh_caster.h"
#include "scenes/scene.h"

namespace shadebench {

struct CameraRays {
  glm::dvec3 origin, right, up, forward;
  double tan_half_fov = 1, aspect = 1;
  int width = 1, height = 1;
  CameraRays(const Camera& c, int width, int height);
  // Direction through image point (x, y) in pixels, y down from the top row.
  glm::dvec3 direction(double x, double y) const;
};

struct SurfaceHit {
  double t = std::numeric_limits<double>::infinity();
  int object = -1;
  glm::dvec3 p, n;     // world position and unit shading normal
  glm::dvec2 uv{0.0};  // the albedo texture coordinate at the hit
  // Mesh hits only: the triangle (index into the object's triangles) and barycentrics, p = b0 v0 + b1 v1 + b2 v2.
  int triangle = -1;
  glm::dvec3 barycentric{0.0};
};

// Which lights reach `p` (world) with unit normal `n`, one shadow ray each, from p moved off the surface
// by kShadowBiasFraction times the scene's size so that a surface never shadows itself. lit[k] = 1: reached.
constexpr double kShadowBiasFraction = 1e-4;  // of the scene's bounding radius: above float's error where Embree casts
class SceneCaster;
void shadow_rays(const SceneCaster& caster, const Scene& scene, const std::vector<Light>& lights, const glm::dvec3& p, const glm::dvec3& n,
                 unsigned char* lit);

class SceneCaster {
 public:
  // `mesh_surfaces`: intersect every object's tessellation, even where it has an analytic surface.
  SceneCaster(const Scene& scene, bool mesh_surfaces = false);
  SurfaceHit cast(const glm::dvec3& origin, const glm::dvec3& direction) const;
  // A shadow ray: whether any surface lies on the ray in (t_min, t_max), whichever way it faces (a
  // mesh's back faces are skipped where the scene culls them: a closed mesh is entered through a front
  // face). t_min keeps a surface that meets the point's own (a wall at the floor's edge) from counting.
  bool occluded(const glm::dvec3& origin, const glm::dvec3& direction, double t_min, double t_max) const;

 private:
  const Scene& scene_;
  bool mesh_surfaces_;
  std::unique_ptr<MeshCaster> meshes_;
};

}  // namespace shadebench
