#include "variants/lightmap/bake_cache.h"

#include <cstring>

#include "harness/core/blob_cache.h"

namespace shadebench {
namespace {
constexpr uint32_t kBakeVersion = 1;  // bump when the baker's output changes: invalidates cached bakes

struct Hasher {
  uint64_t h = 0xcbf29ce484222325ull;
  template <class T>
  void operator()(const T& v) {
    h = fnv1a64(&v, sizeof v, h);
  }
};

struct Sizes {
  int32_t texels_u, texels_v, layers, transforms;
};
}  // namespace

uint64_t bake_key(const Scene& scene, const std::vector<Light>& lights, int texels) {
  Hasher h;
  h(kBakeVersion), h(texels);
  h(scene.global_ambient), h(scene.min_light_distance), h(scene.camera.position);
  for (const SceneObject& o : scene.objects) {
    h(o.chart), h(o.material.ambient), h(o.material.diffuse), h(o.surface.index());
    if (const auto* s = std::get_if<AnalyticSphere>(&o.surface)) h(s->center), h(s->radius);
    if (const auto* r = std::get_if<AnalyticRectangle>(&o.surface))
      h(r->center), h(r->normal), h(r->axis_u), h(r->axis_v), h(r->half_u), h(r->half_v);
  }
  for (const Light& l : lights) h(l.type), h(l.position), h(l.attenuation), h(l.range), h(l.ambient), h(l.diffuse);
  return h.h;
}

std::string serialize_lightmap(const BakedLightmap& m) {
  const Sizes s{m.texels_u, m.texels_v, m.layers, static_cast<int32_t>(m.chart_transform.size())};
  std::string out(sizeof s + m.chart_transform.size() * sizeof(glm::vec4) + m.rgba.size() * sizeof(float), '\0');
  char* p = out.data();
  std::memcpy(p, &s, sizeof s), p += sizeof s;
  std::memcpy(p, m.chart_transform.data(), m.chart_transform.size() * sizeof(glm::vec4)), p += m.chart_transform.size() * sizeof(glm::vec4);
  std::memcpy(p, m.rgba.data(), m.rgba.size() * sizeof(float));
  return out;
}

std::optional<BakedLightmap> deserialize_lightmap(const std::string& bytes) {
  Sizes s{};
  if (bytes.size() < sizeof s) return std::nullopt;
  std::memcpy(&s, bytes.data(), sizeof s);
  if (s.texels_u <= 0 || s.texels_v <= 0 || s.layers < 0 || s.transforms != s.layers) return std::nullopt;
  const size_t floats = static_cast<size_t>(s.texels_u) * s.texels_v * s.layers * 4;
  if (bytes.size() != sizeof s + static_cast<size_t>(s.transforms) * sizeof(glm::vec4) + floats * sizeof(float)) return std::nullopt;
  BakedLightmap m;
  m.texels_u = s.texels_u, m.texels_v = s.texels_v, m.layers = s.layers;
  m.chart_transform.resize(static_cast<size_t>(s.transforms));
  m.rgba.resize(floats);
  const char* p = bytes.data() + sizeof s;
  std::memcpy(m.chart_transform.data(), p, m.chart_transform.size() * sizeof(glm::vec4));
  std::memcpy(m.rgba.data(), p + m.chart_transform.size() * sizeof(glm::vec4), floats * sizeof(float));
  return m;
}

}  // namespace shadebench
