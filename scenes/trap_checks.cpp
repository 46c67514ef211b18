#include "scenes/trap_checks.h"

#include <algorithm>
#include <limits>

namespace shadebench {
namespace {
// The point of triangle abc nearest to the origin (Ericson, Real-Time Collision Detection, 5.1.5,
// with p = 0), by the Voronoi region of the origin.
glm::dvec3 closest_to_origin(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 ab = b - a, ac = c - a, ap = -a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const glm::dvec3 bp = -b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const glm::dvec3 cp = -c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}
}  // namespace

bool normals_can_vanish(const Scene& scene, double min_length) {
  for (const auto& o : scene.objects) {
    const Mesh& m = o.mesh;
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
      const glm::dvec3 a(m.normals[m.indices[t]]), b(m.normals[m.indices[t + 1]]), c(m.normals[m.indices[t + 2]]);
      if (glm::length(closest_to_origin(a, b, c)) < min_length) return true;
    }
  }
  return false;
}

bool lights_can_reach_surfaces(const Scene& scene, const std::vector<Light>& lights, double distance) {
  for (const auto& o : scene.objects) {
    if (o.mesh.positions.empty()) continue;
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (const auto& p : o.mesh.positions) {
      lo = glm::min(lo, o.origin + glm::dvec3(p));
      hi = glm::max(hi, o.origin + glm::dvec3(p));
    }
    for (const Light& l : lights) {
      if (l.type != Light::Type::Point) continue;
      const glm::dvec3 outside = glm::max(glm::max(lo - l.position, l.position - hi), glm::dvec3(0.0));
      if (glm::length(outside) < distance) return true;
    }
  }
  return false;
}

}  // namespace shadebench
