#include "scenes/mesh_charts.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <deque>
#include <memory>
#include <numeric>
#include <unordered_map>

namespace shadebench {
namespace {
using Vec2 = glm::dvec2;

double cross2(const Vec2& a, const Vec2& b) { return a.x * b.y - a.y * b.x; }

// Whether two triangles' interiors overlap (touching along an edge or at a corner does not count):
// no separating axis among their edges' normals, with `eps` of slack for shared edges' rounding.
bool interiors_overlap(const Vec2 a[3], const Vec2 b[3], double eps) {
  const Vec2 lo_a = glm::min(a[0], glm::min(a[1], a[2])), hi_a = glm::max(a[0], glm::max(a[1], a[2]));
  const Vec2 lo_b = glm::min(b[0], glm::min(b[1], b[2])), hi_b = glm::max(b[0], glm::max(b[1], b[2]));
  if (hi_a.x <= lo_b.x + eps || hi_b.x <= lo_a.x + eps || hi_a.y <= lo_b.y + eps || hi_b.y <= lo_a.y + eps) return false;
  for (const Vec2* t : {a, b})
    for (int e = 0; e < 3; ++e) {
      const Vec2 d = t[(e + 1) % 3] - t[e], axis(-d.y, d.x);
      double min_a = INFINITY, max_a = -INFINITY, min_b = INFINITY, max_b = -INFINITY;  // along the axis
      for (int k = 0; k < 3; ++k) {
        const double pa = glm::dot(a[k], axis), pb = glm::dot(b[k], axis);
        min_a = std::min(min_a, pa), max_a = std::max(max_a, pa), min_b = std::min(min_b, pb), max_b = std::max(max_b, pb);
      }
      const double slack = eps * glm::length(axis);
      if (max_a <= min_b + slack || max_b <= min_a + slack) return false;
    }
  return true;
}

// The chart's projected triangles, bucketed on a grid, to find which an incoming triangle could overlap.
// A triangle spanning more than 8 x 8 cells is kept on a list that every query checks, so that no
// overlap is missed however its sizes differ.
class ChartGrid {
 public:
  explicit ChartGrid(double cell) : cell_(cell > 0 && std::isfinite(cell) ? cell : 1.0) {}
  template <class F>
  bool any_near(const Vec2 t[3], F f) const {
    for (uint32_t k : large_)
      if (f(k)) return true;
    int64_t x0, y0, x1, y1;
    if (!range(t, x0, y0, x1, y1)) {  // a query that spans many cells: every bucketed triangle
      for (const auto& cell : cells_)
        for (uint32_t k : cell.second)
          if (f(k)) return true;
      return false;
    }
    for (int64_t y = y0; y <= y1; ++y)
      for (int64_t x = x0; x <= x1; ++x) {
        auto it = cells_.find(key(x, y));
        if (it != cells_.end())
          for (uint32_t k : it->second)
            if (f(k)) return true;
      }
    return false;
  }
  void insert(const Vec2 t[3], uint32_t id) {
    int64_t x0, y0, x1, y1;
    if (!range(t, x0, y0, x1, y1)) {
      large_.push_back(id);
      return;
    }
    for (int64_t y = y0; y <= y1; ++y)
      for (int64_t x = x0; x <= x1; ++x) cells_[key(x, y)].push_back(id);
  }

 private:
  static uint64_t key(int64_t x, int64_t y) { return static_cast<uint64_t>(x) * 0x9e3779b97f4a7c15ull ^ static_cast<uint64_t>(y); }
  // The cells a triangle's box covers; false where that is more than 8 x 8 (or beyond int64's range).
  bool range(const Vec2 t[3], int64_t& x0, int64_t& y0, int64_t& x1, int64_t& y1) const {
    const Vec2 lo = glm::floor(glm::min(t[0], glm::min(t[1], t[2])) / cell_), hi = glm::floor(glm::max(t[0], glm::max(t[1], t[2])) / cell_);
    if (!(hi.x - lo.x < 8 && hi.y - lo.y < 8 && std::abs(lo.x) < 1e15 && std::abs(lo.y) < 1e15)) return false;
    x0 = static_cast<int64_t>(lo.x), y0 = static_cast<int64_t>(lo.y), x1 = static_cast<int64_t>(hi.x), y1 = static_cast<int64_t>(hi.y);
    return true;
  }
  double cell_;
  std::unordered_map<uint64_t, std::vector<uint32_t>> cells_;
  std::vector<uint32_t> large_;
};

struct PositionKey {
  size_t operator()(const glm::vec3& p) const {
    uint32_t b[3];
    std::memcpy(b, &p, sizeof b);
    return (static_cast<size_t>(b[0]) * 73856093u) ^ (static_cast<size_t>(b[1]) * 19349663u) ^ (static_cast<size_t>(b[2]) * 83492791u);
  }
};
// A chart as it grows: the seed's normal and plane (every member is projected onto (u, w)), its
// overlap grid and its triangles.
struct Chart {
  glm::dvec3 n, u, w;
  double eps = 0;
  std::unique_ptr<ChartGrid> grid;
  std::vector<uint32_t> members;
  void project(const Mesh& m, uint32_t t, Vec2 out[3]) const {
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 p(m.positions[m.indices[3 * static_cast<size_t>(t) + k]]);
      out[k] = Vec2(glm::dot(p, u), glm::dot(p, w));
    }
  }
};

// build_mesh_charts, phase by phase.
class ChartBuilder {
 public:
  explicit ChartBuilder(Mesh& mesh) : mesh_(mesh), nt_(mesh.triangle_count()) {}

  void build(std::vector<SceneObject::ChartBox>& charts) {
    measure_faces();
    find_neighbours();
    grow_charts();
    merge_small_charts();
    number_charts();
    turn_charts();
    split_vertices(charts);
  }

 private:
  void measure_faces() {
    face_normal_.resize(nt_), face_area_.resize(nt_);
    std::vector<double> areas;
    for (uint32_t t = 0; t < nt_; ++t) {
      const uint32_t* v = &mesh_.indices[3 * static_cast<size_t>(t)];
      const glm::dvec3 a(mesh_.positions[v[0]]), b(mesh_.positions[v[1]]), c(mesh_.positions[v[2]]);
      const glm::dvec3 n = glm::cross(b - a, c - a);
      face_area_[t] = 0.5 * glm::length(n);
      face_normal_[t] = face_area_[t] > 0 ? n / (2.0 * face_area_[t]) : glm::dvec3(0.0);
      if (face_area_[t] > 0 && std::isfinite(face_area_[t])) areas.push_back(face_area_[t]);
    }
    // The median triangle's size sets the overlap grid's cells: a few triangles to a cell.
    if (!areas.empty()) {
      std::nth_element(areas.begin(), areas.begin() + static_cast<std::ptrdiff_t>(areas.size() / 2), areas.end());
      typical_edge_ = std::sqrt(2.0 * areas[areas.size() / 2]);
    }
  }

  // Neighbours share an edge between the same positions (an OBJ repeats a vertex for each normal or uv).
  // Only an edge of exactly two triangles joins them: an edge of three or more (a non-manifold fin, or a
  // face repeated) is a chart border, so that no edge adds more than two entries. One list per triangle
  // (CSR).
  void find_neighbours() {
    std::unordered_map<glm::vec3, uint32_t, PositionKey> weld;
    std::vector<uint32_t> welded(mesh_.positions.size());
    for (size_t v = 0; v < mesh_.positions.size(); ++v)
      welded[v] = weld.emplace(mesh_.positions[v], static_cast<uint32_t>(weld.size())).first->second;
    std::vector<std::pair<uint64_t, uint32_t>> edges;  // (edge between welded ids, triangle), sorted
    edges.reserve(nt_ * 3);
    for (uint32_t t = 0; t < nt_; ++t)
      for (int e = 0; e < 3; ++e) {
        const uint64_t p = welded[mesh_.indices[3 * static_cast<size_t>(t) + e]];
        const uint64_t q = welded[mesh_.indices[3 * static_cast<size_t>(t) + (e + 1) % 3]];
        if (p != q) edges.emplace_back(std::min(p, q) << 32 | std::max(p, q), t);
      }
    std::sort(edges.begin(), edges.end());
    first_.assign(nt_ + 1, 0);
    auto manifold = [&](size_t a, size_t b) { return b - a == 2 && edges[a].second != edges[a + 1].second; };
    auto each_manifold_edge = [&](auto f) {
      for (size_t a = 0, b = 0; a < edges.size(); a = b) {
        for (b = a; b < edges.size() && edges[b].first == edges[a].first;) ++b;
        if (manifold(a, b)) f(edges[a].second, edges[a + 1].second);
      }
    };
    each_manifold_edge([&](uint32_t x, uint32_t y) { ++first_[x + 1], ++first_[y + 1]; });
    for (size_t t = 0; t < nt_; ++t) first_[t + 1] += first_[t];
    adjacent_.resize(first_[nt_]);
    std::vector<size_t> fill(first_.begin(), first_.end() - 1);
    each_manifold_edge([&](uint32_t x, uint32_t y) { adjacent_[fill[x]++] = y, adjacent_[fill[y]++] = x; });
  }
  void neighbours(uint32_t t, std::vector<uint32_t>& out) const {
    out.assign(adjacent_.begin() + static_cast<std::ptrdiff_t>(first_[t]), adjacent_.begin() + static_cast<std::ptrdiff_t>(first_[t + 1]));
  }

  bool fits(const Chart& c, uint32_t t, double min_cosine, Vec2 q[3]) const {
    if (glm::dot(face_normal_[t], c.n) < min_cosine) return false;
    c.project(mesh_, t, q);
    if (!(cross2(q[1] - q[0], q[2] - q[0]) > 0)) return false;  // it would flip (or vanish) on this plane
    return !c.grid->any_near(q, [&](uint32_t k) {
      const Vec2 other[3] = {projected_[k][0], projected_[k][1], projected_[k][2]};
      return interiors_overlap(q, other, c.eps);
    });
  }
  void accept(Chart& c, int32_t id, uint32_t t, const Vec2 q[3]) {
    chart_of_[t] = id;
    for (int k = 0; k < 3; ++k) projected_[t][static_cast<size_t>(k)] = q[k];
    c.grid->insert(q, t);
    c.members.push_back(t);
  }

  // Seeds in order of decreasing area (ties by index): the large flat parts become the large charts.
  void grow_charts() {
    std::vector<uint32_t> order(nt_);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return face_area_[a] > face_area_[b]; });
    chart_of_.assign(nt_, -1);
    projected_.resize(nt_);
    for (uint32_t seed : order)
      if (chart_of_[seed] < 0) grow_chart(seed);
  }

  void grow_chart(uint32_t seed) {
    const int32_t id = static_cast<int32_t>(grown_.size());
    grown_.emplace_back();
    Chart& c = grown_.back();
    c.n = face_normal_[seed];
    if (glm::length(c.n) == 0) c.n = glm::dvec3(0, 0, 1);  // no area: a chart alone, on any plane
    c.u = glm::normalize(std::abs(c.n.x) < 0.9 ? glm::cross(c.n, glm::dvec3(1, 0, 0)) : glm::cross(c.n, glm::dvec3(0, 1, 0)));
    c.w = glm::cross(c.n, c.u);
    // Cells of the mesh's typical triangle (its seed is the largest one left, or of no area at all).
    c.grid = std::make_unique<ChartGrid>(2.0 * typical_edge_);
    c.eps = 1e-7 * std::sqrt(std::max(face_area_[seed], 1e-300));
    Vec2 q[3];
    c.project(mesh_, seed, q);
    accept(c, id, seed, q);
    if (face_area_[seed] == 0) return;
    std::deque<uint32_t> queue{seed};
    while (!queue.empty()) {
      const uint32_t t = queue.front();
      queue.pop_front();
      neighbours(t, near_);
      for (uint32_t m : near_)
        if (chart_of_[m] < 0 && fits(c, m, kChartNormalCosine, q)) accept(c, id, m, q), queue.push_back(m);
    }
  }

  // Small charts (a few triangles that joined no large one) are merged whole into a neighbouring chart
  // whose plane takes them within kMergeNormalCosine, unflipped and without overlap: fewer charts, fewer
  // rings of padding.
  void merge_small_charts() {
    std::vector<size_t> by_size(grown_.size());
    std::iota(by_size.begin(), by_size.end(), 0);
    std::stable_sort(by_size.begin(), by_size.end(),
                     [&](size_t a, size_t b) { return grown_[a].members.size() < grown_[b].members.size(); });
    for (size_t small : by_size) {
      Chart& c = grown_[small];
      if (c.members.empty() || c.members.size() > kSmallChartTriangles) continue;
      std::vector<int32_t> candidates;
      for (uint32_t t : c.members) {
        neighbours(t, near_);
        for (uint32_t m : near_)
          if (chart_of_[m] != static_cast<int32_t>(small) &&
              std::find(candidates.begin(), candidates.end(), chart_of_[m]) == candidates.end())
            candidates.push_back(chart_of_[m]);
      }
      for (int32_t d : candidates)
        if (merge_into(c, d)) break;
    }
  }

  // The larger chart `d` takes all of `c`, or nothing: nor may the moved triangles overlap each other there.
  bool merge_into(Chart& c, int32_t d) {
    Chart& into = grown_[static_cast<size_t>(d)];
    if (into.members.size() < c.members.size()) return false;
    std::vector<std::array<Vec2, 3>> moved;
    for (uint32_t t : c.members) {
      Vec2 q[3];
      if (!fits(into, t, kMergeNormalCosine, q)) return false;
      for (const auto& m : moved) {
        const Vec2 other[3] = {m[0], m[1], m[2]};
        if (interiors_overlap(q, other, into.eps)) return false;
      }
      moved.push_back({q[0], q[1], q[2]});
    }
    for (size_t k = 0; k < moved.size(); ++k) accept(into, d, c.members[k], moved[k].data());
    c.members.clear();
    return true;
  }

  // The charts that remain, numbered in order.
  void number_charts() {
    for (Chart& c : grown_)
      if (!c.members.empty()) {
        for (uint32_t t : c.members) chart_of_[t] = static_cast<int32_t>(members_.size());
        members_.push_back(std::move(c.members));
      }
  }

  // Each chart turned (in 5 degree steps) to its smallest bounding box.
  void turn_charts() {
    constexpr double kPi = 3.14159265358979323846;
    rotation_.assign(members_.size(), Vec2(1, 0));
    for (size_t c = 0; c < members_.size(); ++c) {
      double best = INFINITY;
      for (int k = 0; k < 18; ++k) {
        const Vec2 r(std::cos(k * kPi / 36), std::sin(k * kPi / 36));
        Vec2 lo(INFINITY), hi(-INFINITY);
        for (uint32_t t : members_[c])
          for (const Vec2& p : projected_[t]) {
            const Vec2 s(r.x * p.x - r.y * p.y, r.y * p.x + r.x * p.y);
            lo = glm::min(lo, s), hi = glm::max(hi, s);
          }
        const double area = (hi.x - lo.x) * (hi.y - lo.y);
        if (area < best - 1e-12 * std::abs(best)) best = area, rotation_[c] = r;
      }
    }
  }

  // Each chart's own vertices, with their chart coordinates, and each chart's box.
  void split_vertices(std::vector<SceneObject::ChartBox>& charts) {
    Mesh out;
    out.indices.reserve(mesh_.indices.size());
    std::unordered_map<uint64_t, uint32_t> split;  // (old vertex, chart) -> new vertex
    charts.assign(members_.size(), SceneObject::ChartBox{glm::dvec2(INFINITY), glm::dvec2(-INFINITY)});
    for (uint32_t t = 0; t < nt_; ++t) {
      const uint32_t c = static_cast<uint32_t>(chart_of_[t]);
      for (int k = 0; k < 3; ++k) {
        const uint32_t v = mesh_.indices[3 * static_cast<size_t>(t) + k];
        auto [it, fresh] = split.emplace(static_cast<uint64_t>(v) << 32 | c, static_cast<uint32_t>(out.positions.size()));
        if (fresh) {
          out.positions.push_back(mesh_.positions[v]);
          out.normals.push_back(mesh_.normals[v]);
          if (!mesh_.uvs.empty()) out.uvs.push_back(mesh_.uvs[v]);
          const Vec2 p = projected_[t][static_cast<size_t>(k)], r = rotation_[c];
          const Vec2 s(r.x * p.x - r.y * p.y, r.y * p.x + r.x * p.y);
          out.chart_uvs.push_back(glm::vec2(s));
          out.chart_ids.push_back(c);
          // The box of what the GPU is given (float), so that every coordinate lies inside it.
          charts[c].min = glm::min(charts[c].min, glm::dvec2(out.chart_uvs.back()));
          charts[c].max = glm::max(charts[c].max, glm::dvec2(out.chart_uvs.back()));
        }
        out.indices.push_back(it->second);
      }
    }
    mesh_ = std::move(out);
  }

  Mesh& mesh_;
  const size_t nt_;
  std::vector<glm::dvec3> face_normal_;
  std::vector<double> face_area_;
  double typical_edge_ = 1.0;
  std::vector<size_t> first_;  // triangle t's neighbours: adjacent_[first_[t] .. first_[t + 1])
  std::vector<uint32_t> adjacent_;
  std::vector<int32_t> chart_of_;
  std::vector<std::array<Vec2, 3>> projected_;
  std::vector<Chart> grown_;
  std::vector<std::vector<uint32_t>> members_;  // the charts kept, numbered
  std::vector<Vec2> rotation_;
  std::vector<uint32_t> near_;  // scratch
};
}  // namespace

void build_mesh_charts(Mesh& mesh, std::vector<SceneObject::ChartBox>& charts) { ChartBuilder(mesh).build(charts); }

}  // namespace shadebench
