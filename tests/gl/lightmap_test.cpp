// The lightmap's atlas and bake (docs/design.md, Lightmaps): charts never bleed into each other under
// bilinear filtering, every texel a triangle touches is baked, rings are filled from covered texels
// only, the baked values are the closed-form ones, shadows leave exactly the ambient term, and the
// bunny's own charts neither flip nor overlap. Expected values are worked out by hand in the comments.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "harness/core/reference/reference_renderer.h"
#include "scenes/generators.h"
#include "scenes/scene_spec.h"
#include "scenes/tessellate.h"
#include "tests/support/gl.h"
#include "variants/lightmap/atlas.h"
#include "variants/lightmap/lightmap_baker.h"
#include "variants/scored_frame.h"

namespace shadebench {
namespace {

// A rectangle object of half sizes (hu, hv) facing cross(v, u), one chart, its exact surface.
SceneObject plane(const std::string& name, glm::dvec3 center, glm::dvec3 u, glm::dvec3 v, double hu, double hv, glm::vec3 ma,
                  glm::vec3 md) {
  SceneObject o;
  o.name = name;
  o.origin = center;
  o.mesh = tessellate_rectangle(glm::vec3(u), glm::vec3(v), static_cast<float>(hu), static_cast<float>(hv), 1, 1);
  o.material.ambient = ma, o.material.diffuse = md, o.material.specular = glm::vec3(0.0f), o.material.shininess = 0.0f;
  o.surface = AnalyticRectangle{center, glm::cross(v, u), u, v, hu, hv};
  o.chart = ChartKind::Planar;
  return o;
}

Scene bare_scene() {
  Scene s;
  s.name = "test";
  s.generator = "test";
  s.camera.position = glm::dvec3(0, 0, 4);
  s.camera.target = glm::dvec3(0);
  s.camera.fov_y_degrees = 45.0f;
  s.camera.near_plane = 0.5;
  s.camera.far_plane = 20.0;
  return s;
}

// Black (Ma = Md = 0) and white (Ma = 1 under G = 1) unit squares side by side facing +z, no light.
Scene black_and_white() {
  Scene s = bare_scene();
  s.objects.push_back(plane("black", {-0.6, 0, 0}, {0, 1, 0}, {1, 0, 0}, 0.5, 0.5, glm::vec3(0.0f), glm::vec3(0.0f)));
  s.objects.push_back(plane("white", {0.6, 0, 0}, {0, 1, 0}, {1, 0, 0}, 0.5, 0.5, glm::vec3(1.0f), glm::vec3(0.0f)));
  s.global_ambient = glm::vec3(1.0f);
  s.min_light_distance = 1e-5;
  return s;
}

std::vector<Light> dark_light() {  // a light that adds nothing (La = Ld = 0)
  Light l;
  l.position = glm::dvec3(0, 0, 2);
  l.ambient = l.diffuse = l.specular = glm::vec3(0.0f);
  return {l};
}

const float* texel_at(const BakedLightmap& m, int page, int x, int y) {
  return &m.rgba[((static_cast<size_t>(page) * m.height + y) * m.width + x) * 4];
}

// GL's bilinear filter with clamp to edge: texel centres at (i + 0.5) / W (OpenGL 4.5, 8.14.2).
float bilinear_red(const BakedLightmap& m, glm::vec3 c) {
  const double x = c.x * m.width - 0.5, y = c.y * m.height - 0.5;
  const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(y));
  const double a = x - i, b = y - j;
  auto at = [&](int u, int v) {
    return static_cast<double>(texel_at(m, static_cast<int>(c.z), std::clamp(u, 0, m.width - 1), std::clamp(v, 0, m.height - 1))[0]);
  };
  return static_cast<float>((1 - a) * (1 - b) * at(i, j) + a * (1 - b) * at(i + 1, j) + (1 - a) * b * at(i, j + 1) +
                            a * b * at(i + 1, j + 1));
}

// Sampled bilinearly along every border of both charts (and just inside), the black chart reads 0 and
// the white one 1: no filter footprint reaches the other chart. Through GL, every pixel of each
// square, its edges included, is its own chart's value.
TEST(Lightmap, TwoChartsSampledAlongTheirBordersShowNoColourOfTheOther) {
  const Scene s = black_and_white();
  for (double density : {3.0, 8.0, 13.0}) {
    SCOPED_TRACE(density);
    const Atlas atlas = build_atlas(s, density);
    const BakedLightmap m = make_atlas_baker(density)->bake(s, dark_light());
    ASSERT_EQ(m.width, atlas.width);
    for (int o = 0; o < 2; ++o)
      for (int k = 0; k <= 400; ++k) {
        const double t = k / 400.0;
        for (glm::dvec2 uv :
             {glm::dvec2(t, 0), glm::dvec2(t, 1), glm::dvec2(0, t), glm::dvec2(1, t), glm::dvec2(t, 1e-3), glm::dvec2(1e-3, t)}) {
          const float v = bilinear_red(m, atlas.coordinate(o, 0, uv));
          if (o == 0)
            ASSERT_EQ(v, 0.0f) << uv.x << "," << uv.y;
          else
            ASSERT_NEAR(v, 1.0f, 1e-6f) << uv.x << "," << uv.y;
        }
      }
  }
  test::egl();
  FrameOptions sw;
  sw.choices.lightmap_density = 3.0;  // few, large texels: a bleed would cover whole pixels
  const ScoredFrame f = render_scored_frame(*find_variant("lightmap"), s, dark_light(), 96, 96, sw);
  size_t seen[2] = {0, 0};
  for (size_t p = 0; p < f.ids.ids.size(); ++p) {
    const int id = static_cast<int>(f.ids.ids[p]) - 1;
    if (id < 0) continue;
    ++seen[id];
    const float r = f.color.pixels[p * 4];
    if (id == 0)
      ASSERT_LE(r, 1e-6f) << p;
    else
      ASSERT_NEAR(r, 1.0f, 2e-3f) << p;  // RGBA16F holds 1 within 2^-11
  }
  EXPECT_GT(seen[0], 500u);
  EXPECT_GT(seen[1], 500u);
}

// Rings: every texel next to a covered one is filled (coverage 2) with its own chart's value, black
// ones too (the mask, not the colour, says what is empty); nothing beyond the rings is written.
TEST(Lightmap, DilationFillsRingsFromCoveredTexelsOnly) {
  const Scene s = black_and_white();
  const double density = 5.0;
  const Atlas atlas = build_atlas(s, density);
  const BakedLightmap m = make_atlas_baker(density)->bake(s, dark_light());
  size_t ring = 0;
  for (const AtlasChart& c : atlas.charts)
    for (int j = 0; j < c.h; ++j)
      for (int i = 0; i < c.w; ++i) {
        const glm::ivec2 xy = c.texel(i, j);
        const size_t at = (static_cast<size_t>(c.page) * m.height + xy.y) * m.width + xy.x;
        bool next_to_covered = false;
        for (int y = j - 1; y <= j + 1; ++y)
          for (int x = i - 1; x <= i + 1; ++x)
            if (x >= 0 && y >= 0 && x < c.w && y < c.h && c.triangle[static_cast<size_t>(y) * c.w + x] >= 0) next_to_covered = true;
        const bool covered = c.triangle[static_cast<size_t>(j) * c.w + i] >= 0;
        const float want = c.object == 0 ? 0.0f : 1.0f;
        if (covered) {
          EXPECT_EQ(m.coverage[at], 1) << i << "," << j;
        } else if (next_to_covered) {
          EXPECT_EQ(m.coverage[at], 2) << i << "," << j;
          EXPECT_EQ(m.rgba[at * 4], want) << i << "," << j;
          ++ring;
        }
      }
  EXPECT_GT(ring, 40u);  // two 5 x 5 charts: 24 ring texels each
  for (size_t t = 0; t < m.coverage.size(); ++t)
    if (m.coverage[t] == 0) {
      ASSERT_EQ(m.rgba[t * 4 + 3], 0.0f) << t;  // never written
    }
}

// The ring extends a chart's slope: with covered texels holding the linear f = 0.1 + 0.01 x + 0.02 y
// (x, y the texel's place on its page), a ring texel whose filled neighbours all have a filled texel
// beyond them gets exactly f; and the texture coordinate of a texel's centre lands on that texel, the
// chart as packed or turned by 180 degrees (what the GPU reads is where the baker wrote).
TEST(Lightmap, TheRingExtendsTheSlopeAndTurnedChartsMapOntoTheirTexels) {
  const Scene s = black_and_white();
  Atlas atlas = build_atlas(s, 6.0);
  BakedLightmap m;
  m.width = atlas.width, m.height = atlas.height, m.pages = atlas.pages;
  m.rgba.assign(static_cast<size_t>(m.width) * m.height * m.pages * 4, 0.0f);
  m.coverage.assign(static_cast<size_t>(m.width) * m.height * m.pages, 0);
  auto f = [](glm::ivec2 xy) { return 0.1f + 0.01f * static_cast<float>(xy.x) + 0.02f * static_cast<float>(xy.y); };
  for (bool turned : {false, true}) {
    SCOPED_TRACE(turned ? "turned" : "as packed");
    for (AtlasChart& c : atlas.charts) c.turned = turned;  // the mapping only: placements may now overlap
    const AtlasChart& c = atlas.charts[0];
    std::fill(m.rgba.begin(), m.rgba.end(), 0.0f), std::fill(m.coverage.begin(), m.coverage.end(), 0);
    auto at = [&](int i, int j) {
      const glm::ivec2 xy = c.texel(i, j);
      return (static_cast<size_t>(c.page) * m.height + xy.y) * m.width + xy.x;
    };
    auto covered = [&](int i, int j) {
      return i >= 0 && j >= 0 && i < c.w && j < c.h && c.triangle[static_cast<size_t>(j) * c.w + i] >= 0;
    };
    for (int j = 0; j < c.h; ++j)
      for (int i = 0; i < c.w; ++i)
        if (covered(i, j)) {
          m.rgba[at(i, j) * 4] = f(c.texel(i, j)), m.coverage[at(i, j)] = 1;
          // The centre's chart coordinate, and the coordinate the GPU is given for it.
          const glm::dvec2 uv = (glm::dvec2(i + 0.5, j + 0.5) - glm::dvec2(kAtlasRing)) / c.uv_scale + c.uv_min;
          const glm::vec3 st = atlas.coordinate(0, 0, uv);
          EXPECT_NEAR(st.x * m.width, c.texel(i, j).x + 0.5, 1e-3) << i << "," << j;
          EXPECT_NEAR(st.y * m.height, c.texel(i, j).y + 0.5, 1e-3) << i << "," << j;
        }
    fill_ring(atlas, c, m);
    size_t exact = 0;
    for (int j = 0; j < c.h; ++j)
      for (int i = 0; i < c.w; ++i) {
        if (covered(i, j) || !c.footprint[static_cast<size_t>(j) * c.w + i]) continue;
        ASSERT_EQ(m.coverage[at(i, j)], 2) << i << "," << j;
        bool all_beyond = true, any = false;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            if (covered(i + dx, j + dy)) any = true, all_beyond = all_beyond && covered(i + 2 * dx, j + 2 * dy);
        if (!any || !all_beyond) continue;
        EXPECT_NEAR(m.rgba[at(i, j) * 4], f(c.texel(i, j)), 2e-6) << i << "," << j;
        ++exact;
      }
    EXPECT_GE(exact, 16u);  // a 6 x 6 chart: the 4 x 6 ring texels along its sides, less corners' neighbours
  }
}

// A 2 x 2 floor (y = 0, facing +y) under one light at (0, 1, 0) with k = (1, 0.5, 0), Ld = 1, Md = 1
// and no ambient: at a texel centre (x, 0, z), d = sqrt(1 + x^2 + z^2), N.L = 1/d, att = 1/(1 + d/2),
// so the bake is 1 / (d (1 + d/2)). At 4 texels per unit the floor's chart is 8 x 8 texels, texel k's
// centre at -0.875 + 0.25 k.
TEST(Lightmap, AFloorUnderOneLightBakesTheAttenuatedLambertValueAtTexelCentres) {
  Scene s = bare_scene();
  s.objects.push_back(plane("floor", {0, 0, 0}, {1, 0, 0}, {0, 0, 1}, 1.0, 1.0, glm::vec3(0.0f), glm::vec3(1.0f)));
  s.min_light_distance = 1e-5;
  Light l;
  l.position = glm::dvec3(0, 1, 0);
  l.attenuation = glm::vec3(1.0f, 0.5f, 0.0f);
  l.ambient = glm::vec3(0.0f), l.diffuse = glm::vec3(1.0f);
  const Atlas atlas = build_atlas(s, 4.0);
  ASSERT_EQ(atlas.charts.size(), 1u);
  const AtlasChart& c = atlas.charts[0];
  ASSERT_EQ(c.w, 8 + 2 * kAtlasRing);
  const BakedLightmap m = make_atlas_baker(4.0)->bake(s, {l});
  struct Expect {
    int kx, kz;
    double value;
  };
  // (0, 0): x = z = -0.875, d^2 = 2.53125, d = 1.5909902576697, 1 / (d (1 + d/2)) = 0.350064642872.
  for (const Expect& e : {Expect{0, 0, 0.350064642872}, Expect{7, 0, 0.350064642872}, Expect{3, 3, 0.653112492240},
                          Expect{3, 4, 0.653112492240}, Expect{2, 5, 0.564159571272}}) {
    const glm::ivec2 xy = c.texel(kAtlasRing + e.kx, kAtlasRing + e.kz);
    const float* t = texel_at(m, c.page, xy.x, xy.y);
    EXPECT_NEAR(t[0], e.value, 1e-6 * e.value) << e.kx << "," << e.kz;
    EXPECT_EQ(t[0], t[1]);
    EXPECT_EQ(t[0], t[2]);
  }
}

// A 1 x 1 x 1 box (top and four sides, facing out) on a 4 x 4 floor, the light at (-3, 3, 0) with
// k = (1, 0, 0), La = 0.1, Ld = 1; G = 0.2, Ma = 0.5, Md = 0.8. On the floor beyond the box's +x side
// (x = 0.875 and 1.125, |z| = 0.125: the segment to the light meets the side x = 0.5 at a height of
// 0.29 and 0.45) the light's direct term is gone: G Ma + La Ma = 0.1 + 0.05 = 0.15 exactly, in the bake
// and in the reference, which casts the same rays. On the light's side, at the floor's corner texel
// (x = z = -1.875), d^2 = 1.265625 + 9 + 3.515625 = 13.78125 and the light adds Md 3/d = 0.646500.
TEST(Lightmap, AShadowedTexelBehindABoxIsExactlyTheAmbientTerm) {
  Scene s = bare_scene();
  const glm::vec3 ma(0.5f), md(0.8f);
  s.objects.push_back(plane("floor", {0, 0, 0}, {1, 0, 0}, {0, 0, 1}, 2.0, 2.0, ma, md));
  s.objects.push_back(plane("box-top", {0, 1, 0}, {1, 0, 0}, {0, 0, 1}, 0.5, 0.5, ma, md));
  s.objects.push_back(plane("box-x+", {0.5, 0.5, 0}, {0, 0, 1}, {0, 1, 0}, 0.5, 0.5, ma, md));
  s.objects.push_back(plane("box-x-", {-0.5, 0.5, 0}, {0, 1, 0}, {0, 0, 1}, 0.5, 0.5, ma, md));
  s.objects.push_back(plane("box-z+", {0, 0.5, 0.5}, {0, 1, 0}, {1, 0, 0}, 0.5, 0.5, ma, md));
  s.objects.push_back(plane("box-z-", {0, 0.5, -0.5}, {1, 0, 0}, {0, 1, 0}, 0.5, 0.5, ma, md));
  for (const SceneObject& o : s.objects)  // each side faces away from the box's centre
    if (o.name != "floor") {
      ASSERT_GT(glm::dot(std::get<AnalyticRectangle>(o.surface).normal, o.origin - glm::dvec3(0, 0.5, 0)), 0.0) << o.name;
    }
  s.global_ambient = glm::vec3(0.2f);
  s.min_light_distance = 1e-5;
  s.shadows = true;
  Light l;
  l.position = glm::dvec3(-3, 3, 0);
  l.attenuation = glm::vec3(1.0f, 0.0f, 0.0f);
  l.ambient = glm::vec3(0.1f), l.diffuse = glm::vec3(1.0f);
  const Atlas atlas = build_atlas(s, 4.0);
  const BakedLightmap m = make_atlas_baker(4.0)->bake(s, {l});
  EXPECT_EQ(m.shadow_rays, m.covered_texels);  // one light: one ray a texel
  const AtlasChart& floor = atlas.charts[0];
  for (int kx : {11, 12})  // x = -2 + (k + 0.5) / 4
    for (int kz : {7, 8}) {
      const glm::ivec2 xy = floor.texel(kAtlasRing + kx, kAtlasRing + kz);
      EXPECT_FLOAT_EQ(texel_at(m, floor.page, xy.x, xy.y)[0], 0.15f) << kx << "," << kz;
    }
  const glm::ivec2 corner = floor.texel(kAtlasRing, kAtlasRing);
  EXPECT_NEAR(texel_at(m, floor.page, corner.x, corner.y)[0], 0.15 + 0.8 * 3.0 / std::sqrt(13.78125), 1e-6);
  // Without shadows the same texels get the light.
  s.shadows = false;
  const BakedLightmap lit = make_atlas_baker(4.0)->bake(s, {l});
  const glm::ivec2 mid = floor.texel(kAtlasRing + 11, kAtlasRing + 7);
  EXPECT_GT(texel_at(lit, floor.page, mid.x, mid.y)[0], 0.5f);
  // The reference: looking at the floor at (1, 0, 0), in the box's shadow, from beyond it.
  s.shadows = true;
  s.camera.position = glm::dvec3(3.5, 0.5, 0.0);
  s.camera.target = glm::dvec3(1.0, 0.0, 0.0);
  const ReferenceImage ref = render_reference(s, {l}, 33, 33, 1);
  ASSERT_EQ(ref.ids.ids[16 * 33 + 16], 1u);  // the floor
  EXPECT_FLOAT_EQ(ref.color.pixels[(16 * 33 + 16) * 4], 0.15f);
}

// Every texel a triangle touches is baked: points strictly inside each triangle of the bunny's charts
// (a barycentric lattice, independent of the rasteriser's edge tests) all land on covered texels.
TEST(Lightmap, EveryTexelATriangleTouchesIsBaked) {
  const Scene s = build_scene(load_scene_spec("bunny"), 0);
  for (double density : {16.0, 64.0}) {
    SCOPED_TRACE(density);
    const BakedLightmap m = make_atlas_baker(density)->bake(s, dark_light());
    const Mesh& mesh = s.objects[0].mesh;
    ASSERT_EQ(m.coordinates.size(), mesh.positions.size());
    constexpr int kN = 9;
    size_t checked = 0;
    // The coverage of the texel under a point of the atlas (s, t, page).
    auto coverage_at = [&](const glm::dvec3& p) {
      const int x = static_cast<int>(std::floor(p.x * m.width)), y = static_cast<int>(std::floor(p.y * m.height));
      return m.coverage[(static_cast<size_t>(std::lround(p.z)) * m.height + y) * m.width + x];
    };
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
      glm::dvec3 c[3];
      for (int k = 0; k < 3; ++k) c[k] = glm::dvec3(m.coordinates[mesh.indices[3 * t + k]]);
      for (int a = 0; a <= kN; ++a)
        for (int b = 0; a + b <= kN; ++b) {
          const double wa = (a + 1.0 / 3.0) / (kN + 1), wb = (b + 1.0 / 3.0) / (kN + 1), wc = 1.0 - wa - wb;
          if (wc <= 0) continue;
          ASSERT_EQ(coverage_at(wa * c[0] + wb * c[1] + wc * c[2]), 1) << "triangle " << t << " point " << a << "," << b;
          ++checked;
        }
      // And along each edge, 1e-3 of the way in from it (texels an edge only grazes).
      for (int e = 0; e < 3; ++e)
        for (int k = 1; k < 10; ++k) {
          glm::dvec3 w(0.0);
          w[e] = (1.0 - 1e-3) * (1.0 - k / 10.0), w[(e + 1) % 3] = (1.0 - 1e-3) * k / 10.0, w[(e + 2) % 3] = 1e-3;
          ASSERT_EQ(coverage_at(w.x * c[0] + w.y * c[1] + w.z * c[2]), 1) << "triangle " << t << " edge " << e << " point " << k;
          ++checked;
        }
    }
    EXPECT_GT(checked, 1000000u);
  }
}

// The bunny's own charts: no triangle flips (positive area in its chart), no two triangles of a chart
// overlap (a fine grid of points, each strictly inside at most one), no two charts' footprints share
// an atlas texel; and the atlas is at least 0.6 utilised from 128 texels per unit (the room at the
// default density too).
TEST(Lightmap, TheBunnysChartsNeitherFlipNorOverlap) {
  const Scene s = build_scene(load_scene_spec("bunny"), 0);
  const SceneObject& o = s.objects[0];
  const Mesh& m = o.mesh;
  ASSERT_EQ(m.chart_uvs.size(), m.positions.size());
  ASSERT_GT(o.mesh_charts.size(), 10u);
  std::vector<std::vector<uint32_t>> members = triangles_by_chart(o, o.mesh_charts.size());
  size_t points = 0;
  for (size_t c = 0; c < members.size(); ++c) {
    const auto& box = o.mesh_charts[c];
    const glm::dvec2 size = box.max - box.min;
    const double step = std::max(size.x, size.y) / 400.0;
    if (!(step > 0)) continue;
    const int nx = static_cast<int>(size.x / step) + 1, ny = static_cast<int>(size.y / step) + 1;
    std::vector<uint8_t> hits(static_cast<size_t>(nx) * ny, 0);
    for (uint32_t t : members[c]) {
      glm::dvec2 q[3];
      for (int k = 0; k < 3; ++k) q[k] = glm::dvec2(m.chart_uvs[m.indices[3 * t + k]]);
      const double area = (q[1].x - q[0].x) * (q[2].y - q[0].y) - (q[2].x - q[0].x) * (q[1].y - q[0].y);
      ASSERT_GT(area, 0.0) << "chart " << c << " triangle " << t << " flips";
      const glm::dvec2 lo = (glm::min(q[0], glm::min(q[1], q[2])) - box.min) / step,
                       hi = (glm::max(q[0], glm::max(q[1], q[2])) - box.min) / step;
      for (int j = std::max(0, static_cast<int>(lo.y) - 1); j < std::min(ny, static_cast<int>(hi.y) + 1); ++j)
        for (int i = std::max(0, static_cast<int>(lo.x) - 1); i < std::min(nx, static_cast<int>(hi.x) + 1); ++i) {
          const glm::dvec2 p = box.min + glm::dvec2((i + 0.5) * step, (j + 0.5) * step);
          bool inside = true;
          for (int e = 0; e < 3 && inside; ++e) {
            const glm::dvec2 a = q[e], d = q[(e + 1) % 3] - a;
            inside = d.x * (p.y - a.y) - d.y * (p.x - a.x) > 1e-12 * glm::dot(d, d);
          }
          if (!inside) continue;
          ASSERT_EQ(hits[static_cast<size_t>(j) * nx + i]++, 0) << "chart " << c << " overlaps itself at triangle " << t;
          ++points;
        }
    }
  }
  EXPECT_GT(points, 100000u);
  const Atlas atlas = build_atlas(s, 128.0);
  std::vector<uint8_t> owner(static_cast<size_t>(atlas.width) * atlas.height * atlas.pages, 0);
  for (const AtlasChart& c : atlas.charts)
    for (int j = 0; j < c.h; ++j)
      for (int i = 0; i < c.w; ++i)
        if (c.footprint[static_cast<size_t>(j) * c.w + i]) {
          const glm::ivec2 xy = c.texel(i, j);
          ASSERT_EQ(owner[(static_cast<size_t>(c.page) * atlas.height + xy.y) * atlas.width + xy.x]++, 0) << "chart " << c.chart;
        }
  EXPECT_GE(atlas.utilization(), 0.6);
  EXPECT_GE(build_atlas(build_scene(load_scene_spec("room"), 10000), kDefaultLightmapDensity).utilization(), 0.6);
}

// A strip 1000 units long at 16 texels per unit would be 16000 texels wide: the atlas is built at the
// highest density a 4096-texel page holds, (4096 - 2 - 1) / 1000, as engines clamp a lightmap's size.
TEST(Lightmap, AChartWiderThanAPageLowersTheDensityToFit) {
  Scene s = bare_scene();
  s.objects.push_back(plane("strip", {0, 0, 0}, {1, 0, 0}, {0, 0, 1}, 500.0, 0.05, glm::vec3(0.5f), glm::vec3(0.5f)));
  const Atlas atlas = build_atlas(s, 16.0);
  EXPECT_EQ(atlas.requested_density, 16.0);
  EXPECT_DOUBLE_EQ(atlas.density, 4093.0 / 1000.0);
  ASSERT_EQ(atlas.charts.size(), 1u);
  EXPECT_LE(atlas.charts[0].w, kMaxAtlasSide);
  EXPECT_EQ(atlas.pages, 1);
  EXPECT_EQ(make_atlas_baker(16.0)->bake(s, dark_light()).density, atlas.density);
}

}  // namespace
}  // namespace shadebench
