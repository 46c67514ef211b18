// Deterministic light placement: each light comes from its own seeded stream (splitmix64 of seed and
// index), so light i does not move when the count changes, and results do not depend on the C++
// library's distributions (which the standard leaves implementation-defined).
#include <cmath>

#include "scenes/generators.h"

namespace shadebench {
namespace {
uint64_t splitmix64(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
}  // namespace

uint64_t light_stream(unsigned seed, int index) {
  return (static_cast<uint64_t>(seed) << 32) ^ static_cast<uint64_t>(index) * 0x632BE59BD9B4E019ull;
}
double uniform01(uint64_t& state) { return static_cast<double>(splitmix64(state) >> 11) * 0x1.0p-53; }

std::vector<Light> layout_lights(const LightRig& rig, int count, const Scene& scene) {
  const Bounds b = scene_bounds(scene);
  const glm::dvec3 center = b.center();
  const double radius = std::max(b.radius(), 1e-30);
  // Lights sit on a shell above the scene, on the camera's side (azimuth within +-75 degrees of the
  // camera's), so that their highlights and lit sides face the viewer.
  glm::dvec3 to_camera = scene.camera.position - center;
  const double camera_azimuth = std::atan2(static_cast<double>(to_camera.z), static_cast<double>(to_camera.x));
  const double pi = 3.14159265358979323846;
  std::vector<Light> lights;
  lights.reserve(count);
  for (int i = 0; i < count; ++i) {
    uint64_t state = light_stream(rig.seed, i);
    double azimuth = camera_azimuth + (uniform01(state) * 2.0 - 1.0) * (75.0 * pi / 180.0);
    double elevation = (25.0 + 40.0 * uniform01(state)) * pi / 180.0;
    double distance = radius * (0.55 + 0.45 * uniform01(state));
    glm::dvec3 dir(std::cos(elevation) * std::cos(azimuth), std::sin(elevation), std::cos(elevation) * std::sin(azimuth));
    // A slight seeded tint per light keeps overlapping highlights distinguishable.
    glm::vec3 tint(0.85f + 0.3f * static_cast<float>(uniform01(state)), 0.85f + 0.3f * static_cast<float>(uniform01(state)),
                   0.85f + 0.3f * static_cast<float>(uniform01(state)));
    Light l;
    l.type = Light::Type::Point;
    l.position = center + dir * distance;
    // Attenuation constants are given for a scene of radius ~10; scale k1, k2 with the scene's size so
    // that a mesh of any scale is lit alike.
    const float scale = static_cast<float>(10.0 / radius);
    l.attenuation = glm::vec3(rig.attenuation.x, rig.attenuation.y * scale, rig.attenuation.z * scale * scale);
    const float inv_n = 1.0f / static_cast<float>(count);
    l.ambient = rig.ambient * inv_n;
    l.diffuse = rig.diffuse * tint * inv_n;
    l.specular = rig.specular * tint * inv_n;
    lights.push_back(l);
  }
  return lights;
}

}  // namespace shadebench
