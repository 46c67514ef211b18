#pragma once
// Which lights can reach which objects (docs/design.md, Light culling), and which objects the camera
// can see. No GL: ProgramVariant turns the lists into per-object draws, the docs derive the radius.
#include <cstdint>
#include <limits>
#include <vector>

#include "scenes/scene.h"

namespace shadebench {

// The error budget of culling: the sum of every dropped contribution at any point stays below this,
// of a full-scale pixel value of 1.
constexpr double kCullingBudget = 1.0 / 255.0;

struct BoundingSphere {
  glm::dvec3 center{0.0};  // world coordinates
  double radius = 0.0;
};
// Each object's mesh bounds (the box's centre and the farthest vertex from it), in world coordinates.
std::vector<BoundingSphere> object_bounds(const Scene& scene);

// The distance beyond which light `l` is dropped. A ranged light: its range (nothing lies beyond).
// A point light without one: where att(d) C falls to kCullingBudget / N, with C the most the light can
// give a channel (La Ma + Ld Md + Ls Ms with the scene's largest material coefficients; N.L, the
// specular factor and an albedo are at most 1) and N the scene's point lights without a range, each of
// which can drop a tail at one point. Directional, or no fall-off (k1 = k2 = 0): infinite.
double influence_radius(const Light& l, const Scene& scene, size_t unranged_point_lights);

// Per object, the indices (ascending) of the lights whose influence reaches its bounding sphere; every
// light when `cull` is false.
std::vector<std::vector<uint32_t>> light_lists(const Scene& scene, const std::vector<Light>& lights, bool cull);
// The same with the objects' bounds already at hand (object_bounds(scene)).
std::vector<std::vector<uint32_t>> light_lists(const Scene& scene, const std::vector<BoundingSphere>& bounds,
                                               const std::vector<Light>& lights, bool cull);

// Whether a sphere (in the frame whose view-projection is given) may be in view: outside any of the six
// clip planes by more than its radius means not. Conservative: a sphere near a plane counts as in.
bool sphere_in_view(const glm::dmat4& view_projection, const glm::dvec3& center, double radius);

}  // namespace shadebench
