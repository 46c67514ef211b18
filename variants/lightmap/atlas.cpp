#include "variants/lightmap/atlas.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace shadebench {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxPages = kMaxAtlasPages;

struct ChartBox {
  glm::dvec2 min{0.0}, max{1.0};  // in chart coordinates
  glm::dvec2 world{1.0};          // the world size the box spans
};

// An object's charts: analytic ones span [0, 1]^2 of their chart coordinate; a mesh's are in world units.
std::vector<ChartBox> object_charts(const SceneObject& o) {
  if (o.chart == ChartKind::Planar)
    if (const auto* r = std::get_if<AnalyticRectangle>(&o.surface)) return {{{0, 0}, {1, 1}, {2 * r->half_u, 2 * r->half_v}}};
  if (o.chart == ChartKind::LatitudeLongitude)
    if (const auto* s = std::get_if<AnalyticSphere>(&o.surface)) return {{{0, 0}, {1, 1}, {2 * kPi * s->radius, kPi * s->radius}}};
  std::vector<ChartBox> out;
  if (o.chart == ChartKind::None && !o.mesh.chart_uvs.empty())
    for (const auto& c : o.mesh_charts) out.push_back({c.min, c.max, c.max - c.min});
  return out;
}

}  // namespace

double atlas_texels_lower_bound(const Scene& scene, double density) {
  double area = 0.0;
  for (const SceneObject& o : scene.objects)
    for (const ChartBox& c : object_charts(o)) area += c.world.x * c.world.y;
  return area * density * density;
}

namespace {
double cross2(const glm::dvec2& a, const glm::dvec2& b) { return a.x * b.y - a.y * b.x; }

// The point of triangle (a, b, c) nearest p, as barycentrics.
glm::dvec3 nearest_barycentric(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, double& dist2) {
  const double area = cross2(b - a, c - a);
  const glm::dvec3 inside(cross2(b - p, c - p) / area, cross2(c - p, a - p) / area, cross2(a - p, b - p) / area);
  if (inside.x >= 0 && inside.y >= 0 && inside.z >= 0) {
    dist2 = 0.0;
    return inside;
  }
  const glm::dvec2 corner[3] = {a, b, c};
  glm::dvec3 best(1, 0, 0);
  dist2 = std::numeric_limits<double>::infinity();
  for (int e = 0; e < 3; ++e) {
    const glm::dvec2 u = corner[e], v = corner[(e + 1) % 3], d = v - u;
    const double len2 = glm::dot(d, d);
    const double t = len2 > 0 ? std::clamp(glm::dot(p - u, d) / len2, 0.0, 1.0) : 0.0;
    const glm::dvec2 q = u + t * d;
    const double d2 = glm::dot(p - q, p - q);
    if (d2 < dist2) {
      dist2 = d2;
      best = glm::dvec3(0.0);
      best[e] = 1.0 - t;
      best[(e + 1) % 3] = t;
    }
  }
  return best;
}

// Every texel the triangle's interior overlaps (an overlap of zero area does not count) gets the
// triangle, sampled at the texel centre or, outside it, at the nearest point inside; the nearest wins.
void rasterise(AtlasChart& c, std::vector<float>& best, int32_t tri, glm::dvec2 q[3]) {
  const double area = cross2(q[1] - q[0], q[2] - q[0]);
  if (!(std::abs(area) > 1e-12)) return;  // no area in the chart: nothing of it is visible in the lightmap
  const double sign = area > 0 ? 1.0 : -1.0;
  const glm::dvec2 lo = glm::min(q[0], glm::min(q[1], q[2])), hi = glm::max(q[0], glm::max(q[1], q[2]));
  const int i0 = std::max(0, static_cast<int>(std::floor(lo.x))), j0 = std::max(0, static_cast<int>(std::floor(lo.y)));
  const int i1 = std::min(c.w - 1, static_cast<int>(std::ceil(hi.x)) - 1), j1 = std::min(c.h - 1, static_cast<int>(std::ceil(hi.y)) - 1);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      bool separated = false;
      for (int e = 0; e < 3 && !separated; ++e) {  // an edge with every corner of the texel outside it
        const glm::dvec2 a = q[e], d = q[(e + 1) % 3] - a;
        separated = true;
        for (int k = 0; k < 4 && separated; ++k) {
          const glm::dvec2 corner(i + (k & 1), j + (k >> 1));
          if (sign * cross2(d, corner - a) > 0) separated = false;
        }
      }
      if (separated) continue;
      double dist2 = 0.0;
      const glm::dvec3 b = nearest_barycentric(glm::dvec2(i + 0.5, j + 0.5), q[0], q[1], q[2], dist2);
      const size_t t = static_cast<size_t>(j) * c.w + i;
      if (dist2 < best[t]) {
        best[t] = static_cast<float>(dist2);
        c.triangle[t] = tri;
        c.bary[t] = glm::vec3(b);
      }
    }
}

AtlasChart raster_chart(const SceneObject& o, int object, uint32_t chart, const ChartBox& box, double density,
                        const std::vector<uint32_t>& triangles) {
  AtlasChart c;
  c.object = object;
  c.chart = chart;
  const glm::dvec2 extent = box.max - box.min;
  const int cw = std::max(1, static_cast<int>(std::ceil(box.world.x * density - 1e-9)));
  const int ch = std::max(1, static_cast<int>(std::ceil(box.world.y * density - 1e-9)));
  if (cw + 2 * kAtlasRing > kMaxAtlasSide || ch + 2 * kAtlasRing > kMaxAtlasSide)  // build_atlas lowered the density first
    throw std::logic_error("object '" + o.name + "': a chart " + std::to_string(cw) + " x " + std::to_string(ch) + " texels");
  c.w = cw + 2 * kAtlasRing;
  c.h = ch + 2 * kAtlasRing;
  c.uv_min = box.min;
  c.uv_scale = glm::dvec2(extent.x > 0 ? cw / extent.x : 0.0, extent.y > 0 ? ch / extent.y : 0.0);
  const size_t n = static_cast<size_t>(c.w) * c.h;
  c.triangle.assign(n, -1);
  c.bary.assign(n, glm::vec3(0.0f));
  std::vector<float> best(n, std::numeric_limits<float>::infinity());
  const Mesh& m = o.mesh;
  for (uint32_t t : triangles) {
    glm::dvec2 q[3];
    for (int k = 0; k < 3; ++k) q[k] = (glm::dvec2(m.chart_uvs[m.indices[3 * t + k]]) - c.uv_min) * c.uv_scale + glm::dvec2(kAtlasRing);
    rasterise(c, best, static_cast<int32_t>(t), q);
  }
  // The footprint: covered texels grown by the ring (Chebyshev distance).
  c.footprint.assign(n, 0);
  for (int j = 0; j < c.h; ++j)
    for (int i = 0; i < c.w; ++i) {
      if (c.triangle[static_cast<size_t>(j) * c.w + i] < 0) continue;
      for (int y = std::max(0, j - kAtlasRing); y <= std::min(c.h - 1, j + kAtlasRing); ++y)
        for (int x = std::max(0, i - kAtlasRing); x <= std::min(c.w - 1, i + kAtlasRing); ++x)
          c.footprint[static_cast<size_t>(y) * c.w + x] = 1;
    }
  return c;
}

struct Profile {
  std::vector<int> bottom, top;  // per column of the box: its footprint's lowest row, one past its highest (empty: bottom > top)
};
Profile profile_of(const AtlasChart& c) {
  Profile p{std::vector<int>(static_cast<size_t>(c.w), c.h), std::vector<int>(static_cast<size_t>(c.w), 0)};
  for (int j = 0; j < c.h; ++j)
    for (int i = 0; i < c.w; ++i)
      if (c.footprint[static_cast<size_t>(j) * c.w + i]) {
        p.bottom[static_cast<size_t>(i)] = std::min(p.bottom[static_cast<size_t>(i)], j);
        p.top[static_cast<size_t>(i)] = j + 1;
      }
  return p;
}

// The profile of the chart turned by 180 degrees.
Profile turned(const Profile& p, int h) {
  const size_t w = p.bottom.size();
  Profile t{std::vector<int>(w), std::vector<int>(w)};
  for (size_t k = 0; k < w; ++k) {
    const bool empty = p.bottom[w - 1 - k] >= p.top[w - 1 - k];
    t.bottom[k] = empty ? h : h - p.top[w - 1 - k];
    t.top[k] = empty ? 0 : h - p.bottom[w - 1 - k];
  }
  return t;
}

// Packs the charts (in `order`) into pages `width` wide: each chart, as it is or turned by 180 degrees,
// drops to the lowest place its footprint's column profile allows above what is packed (no footprints
// overlap), the fewest empty texels under it breaking ties; a chart that would pass the page's top
// starts a new page. Returns the tallest page's height.
int pack(std::vector<AtlasChart>& charts, const std::vector<Profile>& profiles, const std::vector<size_t>& order, int width, int stride,
         int& pages) {
  std::vector<int> heights(static_cast<size_t>(width), 0);
  int page = 0, tallest = 0, page_height = 0;
  for (size_t idx : order) {
    AtlasChart& c = charts[idx];
    const Profile both[2] = {profiles[idx], turned(profiles[idx], c.h)};
    for (int attempt = 0; attempt < 2; ++attempt) {
      int best_x = 0, best_y = std::numeric_limits<int>::max(), best_turn = 0;
      long best_waste = std::numeric_limits<long>::max();
      for (int turn = 0; turn < 2; ++turn) {
        const Profile& p = both[turn];
        for (int x = 0; x + c.w <= width; x += stride) {
          int y = 0;
          for (int k = 0; k < c.w; ++k)
            if (p.bottom[static_cast<size_t>(k)] < p.top[static_cast<size_t>(k)])
              y = std::max(y, heights[static_cast<size_t>(x + k)] - p.bottom[static_cast<size_t>(k)]);
          if (y > best_y) continue;
          long waste = 0;
          for (int k = 0; k < c.w; ++k)
            if (p.bottom[static_cast<size_t>(k)] < p.top[static_cast<size_t>(k)])
              waste += y + p.bottom[static_cast<size_t>(k)] - heights[static_cast<size_t>(x + k)];
          if (y < best_y || waste < best_waste) best_waste = waste, best_y = y, best_x = x, best_turn = turn;
        }
      }
      if (best_y + c.h > kMaxAtlasSide && attempt == 0) {  // the page is full: a new one
        ++page;
        std::fill(heights.begin(), heights.end(), 0);
        page_height = 0;
        continue;
      }
      c.x = best_x, c.y = best_y, c.page = page, c.turned = best_turn == 1;
      const Profile& p = both[best_turn];
      for (int k = 0; k < c.w; ++k)
        if (p.bottom[static_cast<size_t>(k)] < p.top[static_cast<size_t>(k)])
          heights[static_cast<size_t>(best_x + k)] = best_y + p.top[static_cast<size_t>(k)];
      page_height = std::max(page_height, best_y + c.h);
      tallest = std::max(tallest, page_height);
      break;
    }
  }
  pages = page + 1;
  return tallest;
}

int round_up4(int v) { return (v + 3) / 4 * 4; }
}  // namespace

size_t AtlasChart::covered() const {
  return static_cast<size_t>(std::count_if(triangle.begin(), triangle.end(), [](int32_t t) { return t >= 0; }));
}

double Atlas::utilization() const {
  const double texels = static_cast<double>(width) * height * pages;
  return texels > 0 ? static_cast<double>(covered_texels) / texels : 0.0;
}

glm::ivec2 AtlasChart::texel(int i, int j) const { return turned ? glm::ivec2(x + w - 1 - i, y + h - 1 - j) : glm::ivec2(x + i, y + j); }

glm::vec3 Atlas::coordinate(int object, uint32_t chart, const glm::dvec2& chart_uv) const {
  const AtlasChart& c = charts[first_chart[static_cast<size_t>(object)] + chart];
  glm::dvec2 b = (chart_uv - c.uv_min) * c.uv_scale + glm::dvec2(kAtlasRing);
  if (c.turned) b = glm::dvec2(c.w, c.h) - b;
  const glm::dvec2 t = b + glm::dvec2(c.x, c.y);
  return glm::vec3(static_cast<float>(t.x / width), static_cast<float>(t.y / height), static_cast<float>(c.page));
}

std::vector<std::vector<uint32_t>> triangles_by_chart(const SceneObject& o, size_t charts) {
  std::vector<std::vector<uint32_t>> out(charts);
  const Mesh& m = o.mesh;
  for (uint32_t t = 0; t < m.triangle_count(); ++t) {
    const uint32_t c = m.chart_ids.empty() ? 0 : m.chart_ids[m.indices[3 * t]];
    if (c < charts) out[c].push_back(t);
  }
  return out;
}

std::string atlas_unsupported_reason(const Scene& scene) {
  size_t charts = 0;
  for (const auto& o : scene.objects) {
    if (object_charts(o).empty() || o.mesh.chart_uvs.empty())
      return "object '" + o.name + "' has no lightmap chart (analytic spheres and planes have theirs, meshes get theirs when loaded)";
    charts += object_charts(o).size();
  }
  if (charts > kMaxAtlasCharts)  // packing's cost grows with charts times the page's width
    return std::to_string(charts) + " lightmap charts, more than the " + std::to_string(kMaxAtlasCharts) +
           " an atlas packs (a triangle soup: each unconnected triangle is a chart)";
  return {};
}

Atlas build_atlas(const Scene& scene, double requested) {
  if (!(requested > 0.0)) throw std::runtime_error("lightmap density " + std::to_string(requested) + " is not positive");
  // The density the pages can hold, as engines clamp a lightmap to its largest size: every chart within
  // a page, and their area within kMaxPages pages (with room for the packing's gaps).
  double fit = requested, area = 0.0;
  for (const SceneObject& o : scene.objects)
    for (const ChartBox& b : object_charts(o)) {
      const double side = std::max(b.world.x, b.world.y);
      if (side > 0) fit = std::min(fit, (kMaxAtlasSide - 2 * kAtlasRing - 1) / side);
      area += b.world.x * b.world.y;
    }
  // Each chart's box is at least 3 x 3 texels (one covered, its ring) whatever the density.
  size_t charts = 0;
  for (const SceneObject& o : scene.objects) charts += object_charts(o).size();
  const double room = 0.6 * kMaxPages * double(kMaxAtlasSide) * kMaxAtlasSide - 9.0 * static_cast<double>(charts);
  if (room <= 0) throw std::runtime_error(std::to_string(charts) + " lightmap charts do not fit " + std::to_string(kMaxPages) + " pages");
  if (area > 0) fit = std::min(fit, std::sqrt(room / area));
  for (int attempt = 0;; ++attempt) {
    Atlas atlas = build_atlas_at(scene, fit);
    atlas.requested_density = requested;
    if (atlas.pages <= kMaxPages) return atlas;
    if (attempt == 4)
      throw std::runtime_error("the lightmap needs " + std::to_string(atlas.pages) + " pages of " + std::to_string(kMaxAtlasSide) +
                               "^2 at " + std::to_string(fit) + " texels per unit, more than " + std::to_string(kMaxPages));
    fit *= 0.7;
  }
}

Atlas build_atlas_at(const Scene& scene, double density) {
  Atlas atlas;
  atlas.density = density;
  for (size_t o = 0; o < scene.objects.size(); ++o) {
    atlas.first_chart.push_back(atlas.charts.size());
    const std::vector<ChartBox> boxes = object_charts(scene.objects[o]);
    const auto triangles = triangles_by_chart(scene.objects[o], boxes.size());
    for (uint32_t k = 0; k < boxes.size(); ++k)
      atlas.charts.push_back(raster_chart(scene.objects[o], static_cast<int>(o), k, boxes[k], density, triangles[k]));
  }
  std::vector<Profile> profiles;
  double area = 0.0;
  int widest = 1;
  for (const AtlasChart& c : atlas.charts) {
    profiles.push_back(profile_of(c));
    area += static_cast<double>(std::count(c.footprint.begin(), c.footprint.end(), 1));
    widest = std::max(widest, c.w);
    atlas.covered_texels += c.covered();
  }
  std::vector<size_t> order(atlas.charts.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const AtlasChart &x = atlas.charts[a], &y = atlas.charts[b];
    return x.h != y.h ? x.h > y.h : x.w > y.w;
  });
  // A few page widths around the square that would hold the footprints; the one with the fewest texels
  // wins. A pass costs about charts x width x chart width x 2: past 4e8 one width is tried, and past 4e9
  // charts are placed only every 2nd, 4th, ... column (looser, in bounded time).
  double chart_width = 0.0;
  for (const AtlasChart& c : atlas.charts) chart_width += c.w;
  const double work = 2.0 * chart_width * std::min<double>(kMaxAtlasSide, std::sqrt(area));
  int stride = 1;
  while (work / stride > 4e9) stride *= 2;
  const std::vector<double> factors = work > 4e8 ? std::vector<double>{1.1} : std::vector<double>{1.0, 1.1, 1.25, 1.4, 1.6, 2.0};
  double best_texels = std::numeric_limits<double>::infinity();
  int best_width = 0, last_width = 0;
  for (double f : factors) {
    const int width = std::min(kMaxAtlasSide, round_up4(std::max(widest, static_cast<int>(std::ceil(std::sqrt(area) * f)))));
    int pages = 0;
    const int height = round_up4(pack(atlas.charts, profiles, order, width, stride, pages));
    const double texels = static_cast<double>(width) * height * pages;
    if (texels < best_texels) best_texels = texels, best_width = width, atlas.height = height, atlas.pages = pages;
    last_width = width;
    if (width == kMaxAtlasSide) break;
  }
  atlas.width = best_width;
  if (last_width != best_width) atlas.height = round_up4(pack(atlas.charts, profiles, order, best_width, stride, atlas.pages));
  return atlas;
}

}  // namespace shadebench
