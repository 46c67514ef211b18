#include "scenes/obj_loader.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>
#include <unordered_map>

#include "harness/core/input_error.h"
#include "harness/core/input_file.h"
#include "scenes/scene_spec.h"

namespace shadebench {
namespace {
[[noreturn]] void fail(const std::string& path, size_t line, const std::string& what) {
  throw InputError(path + ":" + std::to_string(line) + ": " + what);
}

int resolve(long idx, size_t count, const std::string& path, size_t line, const char* kind) {
  long n = static_cast<long>(count);
  long i = idx > 0 ? idx - 1 : n + idx;
  if (idx == 0 || i < 0 || i >= n)
    fail(path, line, std::string("face refers to ") + kind + " " + std::to_string(idx) + " of " + std::to_string(n));
  return static_cast<int>(i);
}
// A mesh with no extent (every vertex in one place), or too small or large for float32 shading and a
// camera framed on it, would give NaN rays and views: refused with the rule it breaks.
void check_extent(const Mesh& mesh, const std::string& path) {
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  for (const auto& p : mesh.positions) lo = glm::min(lo, glm::dvec3(p)), hi = glm::max(hi, glm::dvec3(p));
  const double diagonal = glm::length(hi - lo);
  char text[64];
  std::snprintf(text, sizeof text, "%g", diagonal);
  if (!(diagonal >= kMinMeshExtent && diagonal <= kMaxMeshExtent))
    throw InputError(path + ": the mesh's bounding box diagonal is " + text + ", outside [1e-4, 1e6] (rescale the mesh)");
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::dvec3 a = mesh.positions[mesh.indices[t]], b = mesh.positions[mesh.indices[t + 1]], c = mesh.positions[mesh.indices[t + 2]];
    if (glm::length(glm::cross(b - a, c - a)) > 1e-12 * diagonal * diagonal) return;
  }
  throw InputError(path + ": every face has zero area (nothing to draw)");
}

// The statements of an OBJ file, one line at a time, into an indexed mesh (a corner's vertex, uv and
// normal become one vertex).
struct ObjReader {
  explicit ObjReader(const std::string& file) : path(file) {}
  const std::string& path;
  std::vector<glm::vec3> vs, vns;
  std::vector<glm::vec2> vts;
  Mesh mesh;
  std::map<std::tuple<int, int, int>, uint32_t> merged;
  bool any_missing_normal = false;
  size_t line_no = 0;

  // One logical line (continuations joined, the comment cut off by parse_obj).
  void statement(const std::string& text, size_t first_line) {
    line_no = first_line;
    std::istringstream ls(text);
    std::vector<std::string> tokens;
    for (std::string t; ls >> t;) tokens.push_back(t);
    if (tokens.empty()) return;
    const std::string& tag = tokens[0];
    // Each number whole ("1.5x" is junk, not 1.5); `needed` of them, up to `extra` more that a triangle
    // renderer ignores (v's w or its r g b, as exporters write them; vt's w).
    auto read_floats = [&](size_t needed, size_t extra, float* out) {
      if (tokens.size() < 1 + needed || tokens.size() > 1 + needed + extra)
        fail(path, line_no,
             "'" + tag + "' takes " + std::to_string(needed) + (extra ? " to " + std::to_string(needed + extra) : "") + " numbers, not " +
                 std::to_string(tokens.size() - 1));
      for (size_t i = 1; i < tokens.size(); ++i) {
        char* end = nullptr;
        const double x = std::strtod(tokens[i].c_str(), &end);
        if (*end != '\0' || !std::isfinite(static_cast<float>(x)))
          fail(path, line_no, "malformed or non-finite '" + tag + "' statement ('" + tokens[i] + "')");
        if (i <= needed) out[i - 1] = static_cast<float>(x);
      }
    };
    if (tag == "v") {
      read_floats(3, 4, &vs.emplace_back().x);
    } else if (tag == "vn") {
      read_floats(3, 0, &vns.emplace_back().x);
    } else if (tag == "vt") {
      glm::vec3 uvw(0.0f);
      read_floats(1, 2, &uvw.x);
      vts.emplace_back(uvw.x, uvw.y);
    } else if (tag == "f") {
      std::vector<uint32_t> poly;
      for (size_t i = 1; i < tokens.size(); ++i) poly.push_back(corner(tokens[i]));
      if (poly.size() < 3) fail(path, line_no, "face with fewer than 3 corners");
      for (size_t k = 1; k + 1 < poly.size(); ++k) mesh.indices.insert(mesh.indices.end(), {poly[0], poly[k], poly[k + 1]});
    }
    // Other statements (o, g, s, usemtl, mtllib, l, p, curves) do not change a triangle mesh: skipped, as
    // tinyobjloader and Blender's importer skip what they do not draw.
  }

  // "v", "v/t", "v//n" or "v/t/n": the mesh's vertex for that combination.
  uint32_t corner(const std::string& text) {
    long vi = 0, ti = 0, ni = 0;
    char* end = nullptr;
    const char* s = text.c_str();
    vi = std::strtol(s, &end, 10);
    if (end == s) fail(path, line_no, "malformed face corner '" + text + "'");
    if (*end == '/') {
      s = end + 1;
      if (*s != '/')
        ti = std::strtol(s, &end, 10);
      else
        end = const_cast<char*>(s);
      if (*end == '/') ni = std::strtol(end + 1, &end, 10);
    }
    if (*end != '\0') fail(path, line_no, "malformed face corner '" + text + "'");
    const int v = resolve(vi, vs.size(), path, line_no, "vertex");
    const int t = ti ? resolve(ti, vts.size(), path, line_no, "texture coordinate") : -1;
    const int n = ni ? resolve(ni, vns.size(), path, line_no, "normal") : -1;
    any_missing_normal = any_missing_normal || n < 0;
    auto [it, fresh] = merged.emplace(std::make_tuple(v, t, n), static_cast<uint32_t>(mesh.positions.size()));
    if (fresh) {
      mesh.positions.push_back(vs[v]);
      mesh.uvs.push_back(t >= 0 ? vts[t] : glm::vec2(0.0f));
      mesh.normals.push_back(n >= 0 ? vns[n] : glm::vec3(0.0f));
    }
    return it->second;
  }
};

// Trap rule (docs/design.md, Conventions): a given normal of zero length is no direction; the
// area-weighted normal of the faces around the vertex stands in (its own face's, on a lone triangle).
void make_normals_unit(Mesh& mesh) {
  std::vector<size_t> repair;
  for (size_t i = 0; i < mesh.normals.size(); ++i) {  // in double: a float's x*x overflows past 1.8e19 and underflows below 1e-19
    const glm::dvec3 d(mesh.normals[i]);
    const double len = glm::length(d);
    if (len > 0.0 && std::isfinite(len))
      mesh.normals[i] = glm::vec3(d / len);
    else
      repair.push_back(i);
  }
  if (repair.empty()) return;
  Mesh smooth = mesh;
  compute_smooth_normals(smooth);
  for (size_t i : repair) mesh.normals[i] = smooth.normals[i];
}
}  // namespace

Mesh load_obj(const std::string& path) {
  require_regular_file(path, kMaxObjFileBytes, "OBJ file");
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open OBJ file (no such file or not readable)");
  return parse_obj(in, path);
}

Mesh parse_obj(std::istream& in, const std::string& path) {
  ObjReader reader(path);
  // Logical lines: a UTF-8 byte-order mark dropped, a comment cut from its '#' to the line's end, a
  // line ending in '\\' joined with the next (as exporters write long faces).
  std::string logical;
  size_t line = 0, first = 1;
  for (std::string text; std::getline(in, text);) {
    ++line;
    if (line == 1 && text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (const size_t hash = text.find('#'); hash != std::string::npos) text.erase(hash);
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.pop_back();
    if (logical.empty()) first = line;
    if (!text.empty() && text.back() == '\\') {
      text.back() = ' ';
      logical += text;
      continue;
    }
    reader.statement(logical + text, first);
    logical.clear();
  }
  if (!logical.empty()) reader.statement(logical, first);
  Mesh& mesh = reader.mesh;
  if (mesh.indices.empty()) throw InputError(path + ": OBJ file has no faces");
  if (mesh.indices.size() / 3 > kMaxObjTriangles)
    throw InputError(path + ": OBJ file has " + std::to_string(mesh.indices.size() / 3) + " triangles, more than " +
                     std::to_string(kMaxObjTriangles));
  check_extent(mesh, path);
  if (reader.any_missing_normal) compute_smooth_normals(mesh);
  make_normals_unit(mesh);
  return std::move(mesh);
}

void compute_smooth_normals(Mesh& mesh) {
  // Accumulate over vertices sharing a position, so that uv seams do not crease the shading.
  struct Hash {
    size_t operator()(const glm::vec3& p) const {
      size_t h = std::hash<float>()(p.x);
      h ^= std::hash<float>()(p.y) * 31 + 0x9e3779b9 + (h << 6);
      return h ^ (std::hash<float>()(p.z) * 131 + (h >> 2));
    }
  };
  std::unordered_map<glm::vec3, glm::dvec3, Hash> sum;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    glm::dvec3 a = mesh.positions[mesh.indices[t]], b = mesh.positions[mesh.indices[t + 1]], c = mesh.positions[mesh.indices[t + 2]];
    glm::dvec3 area_normal = glm::cross(b - a, c - a);  // length = twice the area: area weighting
    for (int k = 0; k < 3; ++k) sum[mesh.positions[mesh.indices[t + k]]] += area_normal;
  }
  mesh.normals.resize(mesh.positions.size());
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    glm::dvec3 n = sum[mesh.positions[i]];
    double len = glm::length(n);
    mesh.normals[i] = len > 0.0 ? glm::vec3(n / len) : glm::vec3(0.0f, 1.0f, 0.0f);
  }
}

Mesh subdivide(const Mesh& in, int levels) {
  Mesh m = in;
  for (int level = 0; level < levels; ++level) {
    Mesh out;
    out.positions = m.positions;
    out.normals = m.normals;
    out.uvs = m.uvs;
    std::unordered_map<uint64_t, uint32_t> midpoint;
    auto mid = [&](uint32_t a, uint32_t b) {
      uint64_t key = a < b ? (uint64_t(a) << 32 | b) : (uint64_t(b) << 32 | a);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      uint32_t id = static_cast<uint32_t>(out.positions.size());
      out.positions.push_back(0.5f * (m.positions[a] + m.positions[b]));
      out.normals.push_back(glm::normalize(m.normals[a] + m.normals[b] + glm::vec3(1e-12f)));
      out.uvs.push_back(0.5f * (m.uvs[a] + m.uvs[b]));
      midpoint.emplace(key, id);
      return id;
    };
    out.indices.reserve(m.indices.size() * 4);
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
      uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
      uint32_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      out.indices.insert(out.indices.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
    }
    m = std::move(out);
  }
  return m;
}

}  // namespace shadebench
