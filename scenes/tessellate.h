#pragma once
// Tessellation of the analytic shapes: latitude-longitude spheres and regular ground grids.
#include <cstddef>

#include "scenes/scene.h"

namespace shadebench {

struct SpheresTessellation {
  int sphere_rings;           // R; segments S = 2R
  int ground_quads_per_side;  // n: n x n quads, 2n^2 triangles
  size_t total_triangles;
};
SpheresTessellation choose_spheres_tessellation(size_t target_triangles);

// R rings, 2R segments; vertices on the exact sphere with exact normals; chart_uv = (longitude, latitude)
// in [0,1]^2 with u periodic; 4R(R-1) triangles, counter-clockwise seen from outside.
Mesh tessellate_sphere(glm::vec3 center, float radius, int rings);
// A side x side square at y = 0 centred on the origin, normal +y, n x n quads.
Mesh tessellate_ground(float side, int quads_per_side);
// A rectangle centred on the origin, s * axis_u + t * axis_v for |s| <= half_u, |t| <= half_v, facing
// cross(axis_v, axis_u), nu x nv quads; chart uv (s, t) mapped to [0, 1]^2, albedo uv in world units.
Mesh tessellate_rectangle(glm::vec3 axis_u, glm::vec3 axis_v, float half_u, float half_v, int nu, int nv);

}  // namespace shadebench
