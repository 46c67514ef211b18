#include "scenes/tessellate.h"

#include <cmath>

namespace shadebench {

Mesh tessellate_sphere(glm::vec3 center, float radius, int rings) {
  const int segments = 2 * rings;
  const double pi = 3.14159265358979323846;
  Mesh m;
  // Rows 0 (north pole) .. rings (south pole). Pole rows hold one vertex per segment, at the segment's
  // middle longitude, so that every pole triangle has its own chart coordinate; inner rows repeat the
  // seam vertex (u = 0 and u = 1) so the chart does not wrap through the mesh.
  auto add_vertex = [&](double u, double v) {
    double theta = pi * v, phi = 2.0 * pi * u;
    glm::dvec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
    if (v == 0.0 || v == 1.0) n = glm::dvec3(0.0, v == 0.0 ? 1.0 : -1.0, 0.0);
    m.positions.push_back(center + radius * glm::vec3(n));
    m.normals.push_back(glm::vec3(n));
    m.uvs.push_back(glm::vec2(static_cast<float>(u), static_cast<float>(v)));
    m.chart_uvs.push_back(glm::vec2(static_cast<float>(u), static_cast<float>(v)));
  };
  std::vector<uint32_t> row_start(rings + 1);
  for (int r = 0; r <= rings; ++r) {
    row_start[r] = static_cast<uint32_t>(m.positions.size());
    double v = static_cast<double>(r) / rings;
    if (r == 0 || r == rings)
      for (int k = 0; k < segments; ++k) add_vertex((k + 0.5) / segments, v);
    else
      for (int k = 0; k <= segments; ++k) add_vertex(static_cast<double>(k) / segments, v);
  }
  auto tri = [&](uint32_t a, uint32_t b, uint32_t c) { m.indices.insert(m.indices.end(), {a, b, c}); };
  for (int k = 0; k < segments; ++k) {
    // North cap: pole vertex k, then row 1 at k+1 and k (counter-clockwise from outside).
    tri(row_start[0] + k, row_start[1] + k + 1, row_start[1] + k);
    // South cap.
    tri(row_start[rings] + k, row_start[rings - 1] + k, row_start[rings - 1] + k + 1);
  }
  for (int r = 1; r + 1 < rings; ++r)
    for (int k = 0; k < segments; ++k) {
      uint32_t a = row_start[r] + k, b = row_start[r + 1] + k, c = row_start[r + 1] + k + 1, d = row_start[r] + k + 1;
      tri(a, c, b);
      tri(a, d, c);
    }
  return m;
}

Mesh tessellate_ground(float side, int n) {
  // x along u, z along v: facing +y; its albedo coordinates span [0, 1] like its chart's.
  Mesh m = tessellate_rectangle(glm::vec3(1, 0, 0), glm::vec3(0, 0, 1), side / 2.0f, side / 2.0f, n, n);
  m.uvs = m.chart_uvs;
  return m;
}

Mesh tessellate_rectangle(glm::vec3 axis_u, glm::vec3 axis_v, float half_u, float half_v, int nu, int nv) {
  Mesh m;
  const glm::vec3 n = glm::normalize(glm::cross(axis_v, axis_u));
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      const float u = static_cast<float>(i) / nu, v = static_cast<float>(j) / nv;
      m.positions.push_back((2.0f * u - 1.0f) * half_u * axis_u + (2.0f * v - 1.0f) * half_v * axis_v);
      m.normals.push_back(n);
      m.uvs.push_back(glm::vec2(2.0f * half_u * u, 2.0f * half_v * v));
      m.chart_uvs.push_back(glm::vec2(u, v));
    }
  auto at = [&](int i, int j) { return static_cast<uint32_t>(j * (nu + 1) + i); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      // Counter-clockwise seen from the normal: (i, j), (i, j + 1), (i + 1, j + 1) as tessellate_ground.
      m.indices.insert(m.indices.end(), {at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  return m;
}

}  // namespace shadebench
