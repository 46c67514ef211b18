#include "harness/calibration/texture_workload.h"

#include <chrono>
#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "scenes/tessellate.h"

namespace shadebench {
namespace {
// Fixed forever, or runs stop being comparable. The spheres scene's layout at 1,000 requested
// triangles (scenes/spheres.cpp), copied so that a change there does not move the calibration.
constexpr int kSphereRings = 5;        // 9 x 80 triangles
constexpr int kGroundQuads = 12;       // 288 triangles
constexpr float kGroundSide = 12.0f, kRadius = 1.0f, kSpacing = 3.0f;
constexpr int kTexels = 256, kLayers = 10;  // one layer per object, as the lightmap variant stores them
constexpr float kPi = 3.14159265358979f;

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Smooth, fixed texel values in [0.1, 1.5]: the lookup's cost does not depend on them, only that they
// are not constant (a constant texture could be cached whole).
std::vector<float> texels() {
  std::vector<float> t(static_cast<size_t>(kTexels) * kTexels * kLayers * 4);
  size_t k = 0;
  for (int layer = 0; layer < kLayers; ++layer)
    for (int y = 0; y < kTexels; ++y)
      for (int x = 0; x < kTexels; ++x) {
        const float u = (x + 0.5f) / kTexels, v = (y + 0.5f) / kTexels;
        const float a = 0.5f + 0.5f * std::sin(2 * kPi * (3 * u + 0.1f * layer)), b = 0.5f + 0.5f * std::cos(2 * kPi * 2 * v);
        t[k++] = 0.1f + 1.4f * a * b;
        t[k++] = 0.1f + 1.4f * a;
        t[k++] = 0.1f + 1.4f * b;
        t[k++] = 1.0f;
      }
  return t;
}
}  // namespace

TextureWorkload::TextureWorkload() {
  auto t0 = std::chrono::steady_clock::now();
  program_ = ShaderProgram("harness/calibration/textured.vert", "harness/calibration/textured.frag", {});
  const glm::mat4 view = glm::lookAt(glm::vec3(0.0f, 7.5f, 10.0f), glm::vec3(0.0f, 0.0f, 0.4f), glm::vec3(0.0f, 1.0f, 0.0f));
  const glm::mat4 projection = glm::perspective(glm::radians(45.0f), 16.0f / 9.0f, 1.0f, 40.0f);
  const glm::mat4 view_projection = projection * view;
  glProgramUniformMatrix4fv(program_.id(), 0, 1, GL_FALSE, glm::value_ptr(view_projection));
  glFinish();
  compile_ms_ = ms_since(t0);

  // Ground (layer 0), then the spheres, in one indexed draw: position, chart uv, layer.
  std::vector<Mesh> meshes{tessellate_ground(kGroundSide, kGroundQuads)};
  for (int iz = 0; iz < 3; ++iz)
    for (int ix = 0; ix < 3; ++ix)
      meshes.push_back(tessellate_sphere(glm::vec3((ix - 1) * kSpacing, kRadius, (iz - 1) * kSpacing), kRadius, kSphereRings));
  std::vector<float> vertices;  // x y z u v, per vertex
  std::vector<uint32_t> layers, indices;
  for (size_t m = 0; m < meshes.size(); ++m) {
    const uint32_t base = static_cast<uint32_t>(layers.size());
    for (size_t i = 0; i < meshes[m].positions.size(); ++i) {
      const glm::vec3& p = meshes[m].positions[i];
      const glm::vec2& uv = meshes[m].chart_uvs[i];
      vertices.insert(vertices.end(), {p.x, p.y, p.z, uv.x, uv.y});
      layers.push_back(static_cast<uint32_t>(m));
    }
    for (uint32_t i : meshes[m].indices) indices.push_back(base + i);
  }
  index_count_ = static_cast<GLsizei>(indices.size());
  const std::vector<float> data = texels();

  t0 = std::chrono::steady_clock::now();
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &buffer_);
  glGenBuffers(1, &indices_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  const size_t vertex_bytes = vertices.size() * sizeof(float), layer_bytes = layers.size() * sizeof(uint32_t);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertex_bytes + layer_bytes), nullptr, GL_STATIC_DRAW);
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(vertex_bytes), vertices.data());
  glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(vertex_bytes), static_cast<GLsizeiptr>(layer_bytes), layers.data());
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 5 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 5 * sizeof(float), reinterpret_cast<const void*>(3 * sizeof(float)));
  glEnableVertexAttribArray(2);
  glVertexAttribIPointer(2, 1, GL_UNSIGNED_INT, 0, reinterpret_cast<const void*>(vertex_bytes));
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(uint32_t)), indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);

  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D_ARRAY, texture_);
  glTexStorage3D(GL_TEXTURE_2D_ARRAY, 1, GL_RGBA16F, kTexels, kTexels, kLayers);
  glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, 0, kTexels, kTexels, kLayers, GL_RGBA, GL_FLOAT, data.data());
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  glFinish();
  upload_ms_ = ms_since(t0);
}

TextureWorkload::~TextureWorkload() {
  glDeleteVertexArrays(1, &vao_);
  glDeleteBuffers(1, &buffer_);
  glDeleteBuffers(1, &indices_);
  glDeleteTextures(1, &texture_);
}

size_t TextureWorkload::texture_bytes() const { return static_cast<size_t>(kTexels) * kTexels * kLayers * 8; }

void TextureWorkload::draw() const {
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glUseProgram(program_.id());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D_ARRAY, texture_);
  glBindVertexArray(vao_);
  glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
}

}  // namespace shadebench
