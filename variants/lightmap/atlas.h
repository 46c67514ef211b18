#pragma once
// A scene's lightmap atlas at a texel density (texels per world unit): every chart of every object
// rasterised on whole texels in its own box, kAtlasPadding texels from any other chart, and packed into pages of at most
// 4096 x 4096 texels. No GL: the baker fills it, the lightmap variant uploads it.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scenes/scene.h"

namespace shadebench {

constexpr int kMaxAtlasSide = 4096;
constexpr int kMaxAtlasPages = 4;          // 67e6 texels: about 3 GiB while baking (samples, floats, the packed copy)
constexpr size_t kMaxAtlasCharts = 16384;  // more is a triangle soup; packing's cost grows with charts x width
// Texels between two charts' covered texels: each chart owns a ring of kAtlasRing texels around its
// covered ones, filled by dilation, and rings never share a texel. A bilinear lookup at a point inside
// a covered texel reads texel centres at most one texel away, so it never reads another chart.
constexpr int kAtlasPadding = 2;
constexpr int kAtlasRing = kAtlasPadding / 2;

// One chart: which texels its triangles touch, the triangle and the point inside it that each such
// texel bakes, and where its box lies in the atlas.
struct AtlasChart {
  int object = 0;
  uint32_t chart = 0;  // the object's chart (Mesh::chart_ids)
  int w = 0, h = 0;    // the box, its ring included
  // chart coordinate -> box texel coordinate (texel (i, j) spans [i, i + 1] x [j, j + 1]):
  // (uv - uv_min) * uv_scale + kAtlasRing.
  glm::dvec2 uv_min{0.0}, uv_scale{1.0};
  std::vector<int32_t> triangle;   // per box texel: the object's triangle it bakes, -1 where none touches
  std::vector<glm::vec3> bary;     // the sample's barycentrics (the texel centre, or the nearest point inside)
  std::vector<uint8_t> footprint;  // covered texels and their ring (what packing keeps apart)
  int x = 0, y = 0, page = 0;      // the box's corner in the atlas
  bool turned = false;             // placed turned by 180 degrees
  size_t covered() const;
  glm::ivec2 texel(int i, int j) const;  // where box texel (i, j) lies on its page
};

struct Atlas {
  double density = 0.0;            // texels per world unit, as built
  double requested_density = 0.0;  // as asked: higher where the pages could not hold it
  int width = 0, height = 0, pages = 0;
  std::vector<AtlasChart> charts;
  std::vector<size_t> first_chart;  // per object: index of its chart 0 in `charts`
  size_t covered_texels = 0;        // texels some triangle touches, over all charts
  // Covered texels over the atlas's texels (xatlas's definition).
  double utilization() const;
  // The lightmap texture coordinate (s, t, page) of an object's vertex: texel centres at (i + 0.5) / W.
  glm::vec3 coordinate(int object, uint32_t chart, const glm::dvec2& chart_uv) const;
};

// Empty when every object has charts (planar or latitude-longitude analytic ones, or a mesh's own),
// else which object has none.
std::string atlas_unsupported_reason(const Scene& scene);
// At `density` texels per world unit, or lower where the pages cannot hold that (a chart wider than a
// page, or more than 4 pages): then at the highest density they hold, as engines clamp a lightmap to
// its largest size. Throws std::runtime_error where even that fails.
Atlas build_atlas(const Scene& scene, double density);
// At exactly `density`, in as many pages as it takes (every chart must fit a page).
Atlas build_atlas_at(const Scene& scene, double density);

// The texels an atlas at `density` needs at least: its charts' boxes (world area x density^2), before
// rings, padding and packing. Cheap (no rasterisation), so that a plan can bound a bake before it starts.
double atlas_texels_lower_bound(const Scene& scene, double density);

// Each chart's triangles (indices into the object's triangles), for `charts` charts.
std::vector<std::vector<uint32_t>> triangles_by_chart(const SceneObject& o, size_t charts);

}  // namespace shadebench
