#include "variants/lightmap/bake_cache.h"

#include <cstring>

#include "harness/core/blob_cache.h"

namespace shadebench {
namespace {
constexpr uint32_t kBakeVersion = 3;  // bump when the baker's output changes: invalidates cached bakes

struct Hasher {
  uint64_t h = 0xcbf29ce484222325ull;
  template <class T>
  void operator()(const T& v) {
    h = fnv1a64(&v, sizeof v, h);
  }
  template <class T>
  void all(const std::vector<T>& v) {
    h = fnv1a64(v.data(), v.size() * sizeof(T), h);
  }
};

struct Header {
  int32_t width, height, pages, reserved;
  uint64_t coordinates, covered_texels, shadow_rays;
};
}  // namespace

uint64_t bake_key(const Scene& scene, const std::vector<Light>& lights, double density) {
  Hasher h;
  h(kBakeVersion), h(density), h(scene.shadows);
  h(scene.global_ambient), h(scene.min_light_distance), h(scene.camera.position);
  for (const SceneObject& o : scene.objects) {
    h(o.chart), h(o.origin), h(o.material.ambient), h(o.material.diffuse), h(o.surface.index());
    if (const auto* s = std::get_if<AnalyticSphere>(&o.surface)) h(s->center), h(s->radius);
    if (const auto* r = std::get_if<AnalyticRectangle>(&o.surface))
      h(r->center), h(r->normal), h(r->axis_u), h(r->axis_v), h(r->half_u), h(r->half_v);
    h.all(o.mesh.indices), h.all(o.mesh.chart_uvs), h.all(o.mesh.chart_ids);
    for (const auto& c : o.mesh_charts) h(c.min), h(c.max);
    if (std::holds_alternative<NoAnalyticSurface>(o.surface) || scene.shadows) h.all(o.mesh.positions), h.all(o.mesh.normals);
  }
  for (const Light& l : lights) h(l.type), h(l.position), h(l.attenuation), h(l.range), h(l.ambient), h(l.diffuse);
  return h.h;
}

std::string serialize_lightmap(const BakedLightmap& m) {
  const Header s{m.width, m.height, m.pages, 0, m.coordinates.size(), m.covered_texels, m.shadow_rays};
  const size_t rgba = m.rgba.size() * sizeof(float), coords = m.coordinates.size() * sizeof(glm::vec3);
  std::string out(sizeof s + rgba + m.coverage.size() + coords, '\0');
  char* p = out.data();
  std::memcpy(p, &s, sizeof s), p += sizeof s;
  std::memcpy(p, m.rgba.data(), rgba), p += rgba;
  std::memcpy(p, m.coverage.data(), m.coverage.size()), p += m.coverage.size();
  std::memcpy(p, m.coordinates.data(), coords);
  return out;
}

std::optional<BakedLightmap> deserialize_lightmap(const std::string& bytes) {
  Header s{};
  if (bytes.size() < sizeof s) return std::nullopt;
  std::memcpy(&s, bytes.data(), sizeof s);
  if (s.width <= 0 || s.height <= 0 || s.pages <= 0 || s.width > 4096 || s.height > 4096 || s.pages > 64) return std::nullopt;
  const size_t texels = static_cast<size_t>(s.width) * s.height * s.pages;
  if (s.coordinates > bytes.size() || s.covered_texels > texels) return std::nullopt;
  const size_t rgba = texels * 4 * sizeof(float), coords = s.coordinates * sizeof(glm::vec3);
  if (bytes.size() != sizeof s + rgba + texels + coords) return std::nullopt;
  BakedLightmap m;
  m.width = s.width, m.height = s.height, m.pages = s.pages;
  m.covered_texels = s.covered_texels, m.shadow_rays = s.shadow_rays;
  m.rgba.resize(texels * 4);
  m.coverage.resize(texels);
  m.coordinates.resize(s.coordinates);
  const char* p = bytes.data() + sizeof s;
  std::memcpy(m.rgba.data(), p, rgba), p += rgba;
  std::memcpy(m.coverage.data(), p, texels), p += texels;
  std::memcpy(m.coordinates.data(), p, coords);
  return m;
}

}  // namespace shadebench
