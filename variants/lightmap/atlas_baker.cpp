#include <algorithm>
#include <cmath>
#include <utility>

#include "harness/core/parallel.h"
#include "harness/core/reference/scene_caster.h"
#include "harness/core/reference/shading_model.h"
#include "scenes/light_culling.h"
#include "variants/lightmap/atlas.h"
#include "variants/lightmap/lightmap_baker.h"

namespace shadebench {
namespace {
constexpr double kPi = 3.14159265358979323846;

struct SurfacePoint {
  glm::dvec3 p, n;
};

// The sample of a texel: on the exact surface at the interpolated chart coordinate where the object
// has one (so that the lightmap's error is its sampling, not the tessellation's), else on the mesh.
SurfacePoint sample_point(const SceneObject& o, uint32_t triangle, const glm::vec3& b) {
  const Mesh& m = o.mesh;
  const uint32_t* v = &m.indices[3 * static_cast<size_t>(triangle)];
  const glm::dvec3 w(b);
  if (o.chart == ChartKind::Planar || o.chart == ChartKind::LatitudeLongitude) {  // the chart is the surface's parameters
    const glm::dvec2 uv = w.x * glm::dvec2(m.chart_uvs[v[0]]) + w.y * glm::dvec2(m.chart_uvs[v[1]]) + w.z * glm::dvec2(m.chart_uvs[v[2]]);
    if (const auto* s = std::get_if<AnalyticSphere>(&o.surface)) {
      const double theta = kPi * uv.y, phi = 2.0 * kPi * uv.x;  // as tessellate_sphere: u longitude, v pole to pole
      const glm::dvec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      return {s->center + s->radius * n, n};
    }
    const auto& r = std::get<AnalyticRectangle>(o.surface);
    return {r.center + (2.0 * uv.x - 1.0) * r.half_u * r.axis_u + (2.0 * uv.y - 1.0) * r.half_v * r.axis_v, r.normal};
  }
  glm::dvec3 p(0.0), n(0.0);
  for (int k = 0; k < 3; ++k) p += w[k] * glm::dvec3(m.positions[v[k]]), n += w[k] * glm::dvec3(m.normals[v[k]]);
  const double len = glm::length(n);
  if (!(len > 1e-3)) {  // a vanishing interpolated normal: the face's, as the reference's trap rule
    const glm::dvec3 a(m.positions[v[0]]), e1 = glm::dvec3(m.positions[v[1]]) - a, e2 = glm::dvec3(m.positions[v[2]]) - a;
    n = glm::cross(e1, e2);
    return {o.origin + p, glm::length(n) > 0 ? glm::normalize(n) : glm::dvec3(0, 1, 0)};
  }
  return {o.origin + p, n / len};
}

class AtlasBaker : public LightmapBaker {
 public:
  explicit AtlasBaker(double density) : density_(density) {}

  std::string unsupported_reason(const Scene& scene) const override { return atlas_unsupported_reason(scene); }

  BakedLightmap bake(const Scene& scene, const std::vector<Light>& lights) const override {
    const Atlas atlas = build_atlas(scene, density_);
    BakedLightmap out;
    out.width = atlas.width, out.height = atlas.height, out.pages = atlas.pages, out.density = atlas.density;
    const size_t texels = static_cast<size_t>(atlas.width) * atlas.height * atlas.pages;
    out.rgba.assign(texels * 4, 0.0f);
    out.coverage.assign(texels, 0);
    out.covered_texels = atlas.covered_texels;
    // Per object, the lights that reach it: a ranged light gives exactly 0 beyond its range, so leaving
    // it out changes nothing (a field of many ranged lights bakes in its lights' time, not N's).
    const std::vector<BoundingSphere> bounds = object_bounds(scene);
    std::vector<std::vector<Light>> reach(scene.objects.size());
    std::vector<std::vector<FrameLight<double>>> frames;
    for (size_t o = 0; o < scene.objects.size(); ++o) {
      for (const Light& l : lights)
        if (!(l.type == Light::Type::Point && l.range > 0.0 && glm::length(l.position - bounds[o].center) - bounds[o].radius >= l.range))
          reach[o].push_back(l);
      frames.push_back(frame_lights<double>(reach[o], scene.camera.position));
    }
    std::unique_ptr<SceneCaster> caster;
    if (scene.shadows) caster = std::make_unique<SceneCaster>(scene);
    // One job per chart row, so that a large chart spreads over the cores.
    std::vector<std::pair<uint32_t, int>> rows;
    for (uint32_t c = 0; c < atlas.charts.size(); ++c)
      for (int j = 0; j < atlas.charts[c].h; ++j) rows.emplace_back(c, j);
    std::vector<size_t> rays(rows.size(), 0);
    const glm::dvec3 g(scene.global_ambient), eye = scene.camera.position;
    parallel_rows(static_cast<int>(rows.size()), [&](int r) {
      const AtlasChart& c = atlas.charts[rows[static_cast<size_t>(r)].first];
      const int j = rows[static_cast<size_t>(r)].second;
      const SceneObject& o = scene.objects[static_cast<size_t>(c.object)];
      std::vector<unsigned char> lit(reach[static_cast<size_t>(c.object)].size(), 1);
      for (int i = 0; i < c.w; ++i) {
        const size_t t = static_cast<size_t>(j) * c.w + i;
        if (c.triangle[t] < 0) continue;
        const SurfacePoint sp = sample_point(o, static_cast<uint32_t>(c.triangle[t]), c.bary[t]);
        if (caster) {
          shadow_rays(*caster, scene, reach[static_cast<size_t>(c.object)], sp.p, sp.n, lit.data());
          rays[static_cast<size_t>(r)] += lit.size();
        }
        // The reference's model and trap rules, without specular; the eye only sets the frame.
        const glm::dvec3 p = sp.p - eye;
        const glm::dvec3 col =
            shade_model<double>(p, sp.n, glm::normalize(-p), o.material, g, frames[static_cast<size_t>(c.object)], scene.min_light_distance,
                                LightingTerms::Lambert, glm::dvec3(1.0), caster ? lit.data() : nullptr);
        const glm::ivec2 xy = c.texel(i, j);
        const size_t at = (static_cast<size_t>(c.page) * atlas.height + xy.y) * atlas.width + xy.x;
        out.rgba[at * 4 + 0] = static_cast<float>(col.x);
        out.rgba[at * 4 + 1] = static_cast<float>(col.y);
        out.rgba[at * 4 + 2] = static_cast<float>(col.z);
        out.rgba[at * 4 + 3] = 1.0f;
        out.coverage[at] = 1;
      }
    });
    for (size_t n : rays) out.shadow_rays += n;
    parallel_rows(static_cast<int>(atlas.charts.size()), [&](int c) { fill_ring(atlas, atlas.charts[static_cast<size_t>(c)], out); });
    for (size_t o = 0; o < scene.objects.size(); ++o) {
      const Mesh& m = scene.objects[o].mesh;
      for (size_t v = 0; v < m.positions.size(); ++v)
        out.coordinates.push_back(
            atlas.coordinate(static_cast<int>(o), m.chart_ids.empty() ? 0 : m.chart_ids[v], glm::dvec2(m.chart_uvs[v])));
    }
    return out;
  }

 private:
  double density_;
};
}  // namespace

// The line keeps a bilinear lookup between a border texel and its ring on the surface's slope
// (docs/design.md, Lightmaps); the mask, never the colour, says what is empty (black is not empty).
void fill_ring(const Atlas& atlas, const AtlasChart& c, BakedLightmap& out) {
  auto at = [&](int i, int j) {
    const glm::ivec2 xy = c.texel(i, j);
    return (static_cast<size_t>(c.page) * atlas.height + xy.y) * atlas.width + xy.x;
  };
  auto value = [&](int i, int j) {
    const float* src = &out.rgba[at(i, j) * 4];
    return glm::dvec3(src[0], src[1], src[2]);
  };
  std::vector<uint8_t> filled(static_cast<size_t>(c.w) * c.h);
  for (int j = 0; j < c.h; ++j)
    for (int i = 0; i < c.w; ++i) filled[static_cast<size_t>(j) * c.w + i] = c.triangle[static_cast<size_t>(j) * c.w + i] >= 0;
  auto is_filled = [&](int i, int j) { return i >= 0 && j >= 0 && i < c.w && j < c.h && filled[static_cast<size_t>(j) * c.w + i]; };
  for (int pass = 0; pass < kAtlasRing; ++pass) {
    std::vector<uint8_t> next = filled;
    for (int j = 0; j < c.h; ++j)
      for (int i = 0; i < c.w; ++i) {
        const size_t t = static_cast<size_t>(j) * c.w + i;
        if (filled[t] || !c.footprint[t]) continue;
        glm::dvec3 sum(0.0);
        int n = 0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            if (!is_filled(i + dx, j + dy)) continue;
            const glm::dvec3 near = value(i + dx, j + dy);
            sum += is_filled(i + 2 * dx, j + 2 * dy) ? glm::max(2.0 * near - value(i + 2 * dx, j + 2 * dy), glm::dvec3(0.0)) : near;
            ++n;
          }
        if (!n) continue;
        float* dst = &out.rgba[at(i, j) * 4];
        dst[0] = static_cast<float>(sum.x / n), dst[1] = static_cast<float>(sum.y / n), dst[2] = static_cast<float>(sum.z / n);
        dst[3] = 1.0f;
        out.coverage[at(i, j)] = 2;
        next[t] = 1;
      }
    filled = std::move(next);
  }
}

double BakedLightmap::utilization() const {
  const double texels = static_cast<double>(width) * height * pages;
  return texels > 0 ? static_cast<double>(covered_texels) / texels : 0.0;
}

std::unique_ptr<LightmapBaker> make_atlas_baker(double density) { return std::make_unique<AtlasBaker>(density); }

}  // namespace shadebench
