#include "harness/calibration/calibration.h"

#include <chrono>
#include <vector>

#include "scenes/tessellate.h"

namespace shadebench {
namespace {
// 4R(R-1) triangles: fixed forever, or runs stop being comparable.
constexpr int kRings = 72;        // 20,448
constexpr int kDenseRings = 158;  // 99,224: the size of the heaviest quick and ci cases (1e5)
double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
// Positions, then normals, in one buffer bound to `vao` as attributes 0 and 1 (the vao stays bound).
void upload_vertices(GLuint vao, GLuint buffer, const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals) {
  std::vector<float> data;
  for (const auto* v : {&positions, &normals})
    for (const auto& p : *v)
      for (int k = 0; k < 3; ++k) data.push_back(p[k]);
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, reinterpret_cast<const void*>(positions.size() * 12));
}
}  // namespace

Calibration::Calibration() {
  auto t0 = std::chrono::steady_clock::now();
  flat_ = ShaderProgram("harness/calibration/fullscreen.vert", "harness/calibration/flat.frag", {});
  mesh_ = ShaderProgram("harness/calibration/mesh.vert", "harness/calibration/mesh.frag", {});
  glFinish();
  compile_ms_ = ms_since(t0);

  // The sphere, unindexed: every triangle's corners in turn.
  Mesh sphere = tessellate_sphere(glm::vec3(0.0f), 0.8f, kRings);
  std::vector<glm::vec3> positions, normals;
  for (uint32_t i : sphere.indices) positions.push_back(sphere.positions[i]), normals.push_back(sphere.normals[i]);
  vertex_count_ = static_cast<GLsizei>(sphere.indices.size());
  t0 = std::chrono::steady_clock::now();
  glGenVertexArrays(1, &vao_);
  glGenVertexArrays(1, &empty_vao_);
  glGenBuffers(1, &buffer_);
  upload_vertices(vao_, buffer_, positions, normals);
  glBindVertexArray(0);
  glFinish();
  upload_ms_ = ms_since(t0);

  // The dense sphere, indexed like the variants' default draw path.
  Mesh dense = tessellate_sphere(glm::vec3(0.0f), 0.8f, kDenseRings);
  dense_index_count_ = static_cast<GLsizei>(dense.indices.size());
  t0 = std::chrono::steady_clock::now();
  glGenVertexArrays(1, &dense_vao_);
  glGenBuffers(1, &dense_buffer_);
  glGenBuffers(1, &dense_indices_);
  upload_vertices(dense_vao_, dense_buffer_, dense.positions, dense.normals);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, dense_indices_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(dense.indices.size() * sizeof(uint32_t)), dense.indices.data(),
               GL_STATIC_DRAW);
  glBindVertexArray(0);
  glFinish();
  dense_upload_ms_ = ms_since(t0);
}

Calibration::~Calibration() {
  glDeleteVertexArrays(1, &vao_);
  glDeleteVertexArrays(1, &empty_vao_);
  glDeleteBuffers(1, &buffer_);
  glDeleteVertexArrays(1, &dense_vao_);
  glDeleteBuffers(1, &dense_buffer_);
  glDeleteBuffers(1, &dense_indices_);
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
  glDrawArrays(GL_TRIANGLES, 0, vertex_count_);
}

void Calibration::draw_dense() const {
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glUseProgram(mesh_.id());
  glBindVertexArray(dense_vao_);
  glDrawElements(GL_TRIANGLES, dense_index_count_, GL_UNSIGNED_INT, nullptr);
}

}  // namespace shadebench
