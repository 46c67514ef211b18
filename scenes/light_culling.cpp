#include "scenes/light_culling.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_access.hpp>

namespace shadebench {

std::vector<BoundingSphere> object_bounds(const Scene& scene) {
  std::vector<BoundingSphere> out;
  out.reserve(scene.objects.size());
  for (const SceneObject& o : scene.objects) {
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (const glm::vec3& p : o.mesh.positions) lo = glm::min(lo, glm::dvec3(p)), hi = glm::max(hi, glm::dvec3(p));
    BoundingSphere b;
    if (o.mesh.positions.empty()) {
      b.center = o.origin;
    } else {
      const glm::dvec3 c = 0.5 * (lo + hi);
      for (const glm::vec3& p : o.mesh.positions) b.radius = std::max(b.radius, glm::length(glm::dvec3(p) - c));
      b.center = o.origin + c;
      b.radius *= 1.0 + 1e-6;  // the float offsets' rounding
    }
    out.push_back(b);
  }
  return out;
}

double influence_radius(const Light& l, const Scene& scene, size_t unranged_point_lights) {
  constexpr double kInfinite = std::numeric_limits<double>::infinity();
  if (l.type == Light::Type::Directional) return kInfinite;
  if (l.range > 0.0) return l.range;
  double ma = 0.0, md = 0.0, ms = 0.0;
  for (const SceneObject& o : scene.objects)
    for (int c = 0; c < 3; ++c)
      ma = std::max(ma, double(o.material.ambient[c])), md = std::max(md, double(o.material.diffuse[c])),
      ms = std::max(ms, double(o.material.specular[c]));
  double most = 0.0;
  for (int c = 0; c < 3; ++c) most = std::max(most, l.ambient[c] * ma + l.diffuse[c] * md + l.specular[c] * ms);
  if (most <= 0.0) return 0.0;  // a black light gives nothing anywhere
  const double k0 = l.attenuation.x, k1 = l.attenuation.y, k2 = l.attenuation.z;
  if (k1 <= 0.0 && k2 <= 0.0) return kInfinite;
  // att(R) most = budget / N  <=>  k2 R^2 + k1 R + k0 - most N / budget = 0, the positive root.
  const double c = k0 - most * static_cast<double>(std::max<size_t>(1, unranged_point_lights)) / kCullingBudget;
  if (c >= 0.0) return 0.0;  // below the budget even at d = 0
  if (k2 <= 0.0) return -c / k1;
  return (-k1 + std::sqrt(k1 * k1 - 4.0 * k2 * c)) / (2.0 * k2);
}

std::vector<std::vector<uint32_t>> light_lists(const Scene& scene, const std::vector<Light>& lights, bool cull) {
  return light_lists(scene, object_bounds(scene), lights, cull);
}

std::vector<std::vector<uint32_t>> light_lists(const Scene& scene, const std::vector<BoundingSphere>& bounds,
                                               const std::vector<Light>& lights, bool cull) {
  std::vector<std::vector<uint32_t>> out(scene.objects.size());
  size_t unranged = 0;
  for (const Light& l : lights) unranged += l.type == Light::Type::Point && !(l.range > 0.0);
  std::vector<double> radius(lights.size());
  for (size_t i = 0; i < lights.size(); ++i) radius[i] = cull ? influence_radius(lights[i], scene, unranged) : INFINITY;
  for (size_t o = 0; o < bounds.size(); ++o)
    for (size_t i = 0; i < lights.size(); ++i) {
      // Every point of the object is at least |p - c| - r from the light: beyond its radius, dropped.
      const bool reaches = std::isinf(radius[i]) || glm::length(lights[i].position - bounds[o].center) - bounds[o].radius < radius[i];
      if (reaches) out[o].push_back(static_cast<uint32_t>(i));
    }
  return out;
}

bool sphere_in_view(const glm::dmat4& m, const glm::dvec3& center, double radius) {
  // The clip planes from the matrix's rows (Gribb and Hartmann): row 3 +- row k.
  const glm::dvec4 c(center, 1.0);
  for (int k = 0; k < 3; ++k)
    for (double sign : {1.0, -1.0}) {
      const glm::dvec4 plane = glm::row(m, 3) + sign * glm::row(m, k);
      const double len = glm::length(glm::dvec3(plane));
      // The margin covers a matrix rounded to float (relative 6e-8 per entry) and more.
      if (len > 0.0 && glm::dot(plane, c) / len < -radius * (1.0 + 1e-5) - 1e-5 * (1.0 + glm::length(center))) return false;
    }
  return true;
}

}  // namespace shadebench
