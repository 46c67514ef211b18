#include "variants/lightmap/bake_cache.h"

#include "scenes/scene_key.h"
#include "variants/lightmap/atlas.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace shadebench {
namespace {
constexpr uint32_t kBakeVersion = 7;   // bump when the baker's output or its key changes: invalidates cached bakes
constexpr float kPagePeak = 32768.0f;  // what a page's largest value is stored as (half floats reach 65504)

struct Header {
  int32_t width, height, pages, reserved;
  uint64_t coordinates, covered_texels, shadow_rays;
  double density;
};
}  // namespace

uint64_t bake_key(const Scene& scene, const std::vector<Light>& lights, double density) {
  ContentHash h;
  h.add(kBakeVersion).add(density);
  SceneKeyParts parts;  // its texels hold no specular and no albedo, and shadows are cast on the meshes
  parts.view = false, parts.specular = false, parts.albedo = false, parts.charts = true, parts.meshes = scene.shadows;
  add_scene(h, scene, lights, parts);
  return h.value();
}

double LightmapView::utilization() const {
  const double texels = static_cast<double>(width) * height * pages;
  return texels > 0 ? static_cast<double>(covered_texels) / texels : 0.0;
}

std::shared_ptr<const Blob> pack_lightmap(const BakedLightmap& m) {
  const size_t page_texels = static_cast<size_t>(m.width) * m.height, texels = page_texels * static_cast<size_t>(m.pages);
  const Header h{m.width, m.height, m.pages, 0, m.coordinates.size(), m.covered_texels, m.shadow_rays, m.density};
  auto out = std::make_shared<Blob>(sizeof h + (static_cast<size_t>(m.pages) + texels * 3) * sizeof(float) +
                                    m.coordinates.size() * sizeof(glm::vec3));
  char* p = out->data();
  std::memcpy(p, &h, sizeof h), p += sizeof h;
  float* scales = reinterpret_cast<float*>(p);
  float* rgb = scales + m.pages;
  for (int page = 0; page < m.pages; ++page) {
    const float* src = m.rgba.data() + static_cast<size_t>(page) * page_texels * 4;
    float peak = 0.0f;
    for (size_t t = 0; t < page_texels; ++t) peak = std::max({peak, src[4 * t], src[4 * t + 1], src[4 * t + 2]});
    // The page's peak lands on 2^15: RGBA16F's normal range then spans 2^15 down to 6e-5 (2^-14) of it.
    const float scale = peak / kPagePeak > 0.0f && std::isfinite(peak) ? peak / kPagePeak : 1.0f;
    scales[page] = scale;
    float* dst = rgb + static_cast<size_t>(page) * page_texels * 3;
    for (size_t t = 0; t < page_texels; ++t)
      for (int c = 0; c < 3; ++c) dst[3 * t + c] = src[4 * t + c] / scale;
  }
  std::memcpy(rgb + texels * 3, m.coordinates.data(), m.coordinates.size() * sizeof(glm::vec3));
  return out;
}

std::optional<LightmapView> view_lightmap(const Blob& bytes) {
  Header h{};
  if (bytes.size() < sizeof h) return std::nullopt;
  std::memcpy(&h, bytes.data(), sizeof h);
  if (h.width <= 0 || h.height <= 0 || h.pages <= 0 || h.width > kMaxAtlasSide || h.height > kMaxAtlasSide || h.pages > kMaxAtlasPages)
    return std::nullopt;
  const size_t texels = static_cast<size_t>(h.width) * h.height * h.pages;
  if (h.coordinates > bytes.size() || h.covered_texels > texels) return std::nullopt;
  if (bytes.size() != sizeof h + (static_cast<size_t>(h.pages) + texels * 3) * sizeof(float) + h.coordinates * sizeof(glm::vec3))
    return std::nullopt;
  LightmapView v;
  v.width = h.width, v.height = h.height, v.pages = h.pages;
  v.covered_texels = h.covered_texels, v.shadow_rays = h.shadow_rays, v.density = h.density;
  if (!(h.density > 0.0) || !std::isfinite(h.density)) return std::nullopt;
  v.scales = reinterpret_cast<const float*>(bytes.data() + sizeof h);
  v.rgb = v.scales + h.pages;
  v.coordinates = reinterpret_cast<const glm::vec3*>(v.rgb + texels * 3);
  v.coordinate_count = h.coordinates;
  for (int p = 0; p < h.pages; ++p)
    if (!(v.scales[p] > 0.0f) || !std::isfinite(v.scales[p])) return std::nullopt;
  for (size_t i = 0; i < v.coordinate_count; ++i) {  // a page that exists, at a finite place
    const glm::vec3 c = v.coordinates[i];
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !(c.z >= 0.0f) || c.z >= static_cast<float>(h.pages) || c.z != std::floor(c.z))
      return std::nullopt;
  }
  return v;
}

}  // namespace shadebench
