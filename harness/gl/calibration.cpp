#include "harness/gl/calibration.h"

#include <cmath>

namespace shadebench {

std::vector<float> Calibration::sphere_vertices() {
  // Latitude-longitude: rings + 1 rows of 2 rings + 1 points from pole to pole, radius 0.8; each band
  // of quads as two triangles, the pole bands as one, counter-clockwise seen from outside.
  constexpr int segments = 2 * kRings;
  constexpr double kPi = 3.14159265358979323846, kRadius = 0.8;
  auto point = [](int row, int column, float* out) {
    const double theta = kPi * row / kRings, phi = 2.0 * kPi * column / segments;
    const double n[3] = {std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
    for (int k = 0; k < 3; ++k) out[k] = static_cast<float>(kRadius * n[k]), out[3 + k] = static_cast<float>(n[k]);
  };
  std::vector<float> v;
  v.reserve(static_cast<size_t>(4 * kRings * (kRings - 1)) * 3 * 6);
  auto triangle = [&](int r0, int c0, int r1, int c1, int r2, int c2) {
    float p[6];
    for (auto [r, c] : {std::pair{r0, c0}, std::pair{r1, c1}, std::pair{r2, c2}}) {
      point(r, c, p);
      v.insert(v.end(), p, p + 6);
    }
  };
  for (int r = 0; r < kRings; ++r)
    for (int c = 0; c < segments; ++c) {
      if (r > 0) triangle(r, c, r, c + 1, r + 1, c + 1);
      if (r + 1 < kRings) triangle(r, c, r + 1, c + 1, r + 1, c);
    }
  return v;
}

Calibration::Calibration() {
  flat_ = ShaderProgram("harness/gl/calibration_fullscreen.vert", "harness/gl/calibration_flat.frag", {});
  mesh_ = ShaderProgram("harness/gl/calibration_mesh.vert", "harness/gl/calibration_mesh.frag", {});
  const std::vector<float> data = sphere_vertices();
  vertex_count_ = data.size() / 6;
  // Attribute by attribute, as the scene geometry is stored (positions, then normals).
  std::vector<float> blocks(data.size());
  for (size_t i = 0; i < vertex_count_; ++i)
    for (int k = 0; k < 3; ++k) blocks[i * 3 + k] = data[i * 6 + k], blocks[(vertex_count_ + i) * 3 + k] = data[i * 6 + 3 + k];
  glGenVertexArrays(1, &vao_);
  glGenVertexArrays(1, &empty_vao_);
  glGenBuffers(1, &buffer_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(blocks.size() * sizeof(float)), blocks.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, reinterpret_cast<const void*>(vertex_count_ * 12));
  glBindVertexArray(0);
  glFinish();
}

Calibration::~Calibration() {
  glDeleteVertexArrays(1, &vao_);
  glDeleteVertexArrays(1, &empty_vao_);
  glDeleteBuffers(1, &buffer_);
}

void Calibration::draw() const {
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glUseProgram(flat_.id());
  glBindVertexArray(empty_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glUseProgram(mesh_.id());
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertex_count_));
}

}  // namespace shadebench
