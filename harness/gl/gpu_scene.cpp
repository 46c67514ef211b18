#include "harness/gl/gpu_scene.h"

#include <chrono>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "harness/input_error.h"

namespace shadebench {
namespace {
struct GpuVertex {  // 44 bytes, interleaved
  float position[3];
  float normal[3];
  float uv[2];
  float chart_uv[2];
  uint32_t object;
};
static_assert(sizeof(GpuVertex) == 44, "GpuVertex layout");

struct GpuMaterial {  // std430: three vec4
  float ambient[4];
  float diffuse[4];
  float specular_shininess[4];
};
struct GpuLight {  // std430: five vec4 = 80 bytes
  float position[4];     // w = 1 point, 0 directional (xyz = direction towards the light)
  float attenuation[4];  // k0, k1, k2
  float ambient[4];
  float diffuse[4];
  float specular[4];
};

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

GpuVertex vertex_of(const SceneObject& o, uint32_t i, uint32_t object) {
  const Mesh& m = o.mesh;
  GpuVertex v{};
  for (int k = 0; k < 3; ++k) {
    v.position[k] = m.positions[i][k];
    v.normal[k] = m.normals[i][k];
  }
  if (!m.uvs.empty()) v.uv[0] = m.uvs[i].x, v.uv[1] = m.uvs[i].y;
  if (!m.chart_uvs.empty()) v.chart_uv[0] = m.chart_uvs[i].x, v.chart_uv[1] = m.chart_uvs[i].y;
  v.object = object;
  return v;
}
}  // namespace

std::string to_string(DrawPath p) { return p == DrawPath::Arrays ? "arrays" : "elements"; }

DrawPath parse_draw_path(const std::string& name) {
  if (name == "arrays") return DrawPath::Arrays;
  if (name == "elements") return DrawPath::Elements;
  throw InputError("--draw: unknown draw path '" + name + "' (known: arrays, elements)");
}

GpuGeometry::GpuGeometry(const Scene& scene, DrawPath path) : path_(path) {
  std::vector<GpuVertex> vertices;
  std::vector<uint32_t> indices;
  object_count_ = static_cast<int>(scene.objects.size());
  triangles_ = scene.triangle_count();
  if (path == DrawPath::Arrays) {
    vertices.reserve(triangles_ * 3);
    for (size_t o = 0; o < scene.objects.size(); ++o)
      for (uint32_t i : scene.objects[o].mesh.indices) vertices.push_back(vertex_of(scene.objects[o], i, static_cast<uint32_t>(o)));
  } else {
    vertices.reserve(scene.vertex_count());
    indices.reserve(triangles_ * 3);
    for (size_t o = 0; o < scene.objects.size(); ++o) {
      const Mesh& m = scene.objects[o].mesh;
      uint32_t base = static_cast<uint32_t>(vertices.size());
      for (uint32_t i = 0; i < m.positions.size(); ++i) vertices.push_back(vertex_of(scene.objects[o], i, static_cast<uint32_t>(o)));
      for (uint32_t i : m.indices) indices.push_back(base + i);
    }
  }
  std::vector<GpuMaterial> materials;
  for (const auto& o : scene.objects) {
    const Material& m = o.material;
    materials.push_back(GpuMaterial{{m.ambient.x, m.ambient.y, m.ambient.z, 0},
                                    {m.diffuse.x, m.diffuse.y, m.diffuse.z, 0},
                                    {m.specular.x, m.specular.y, m.specular.z, m.shininess}});
  }
  glFinish();
  auto t0 = std::chrono::steady_clock::now();
  glGenBuffers(1, &vertices_);
  glBindBuffer(GL_ARRAY_BUFFER, vertices_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(GpuVertex)), vertices.data(), GL_STATIC_DRAW);
  vertex_count_ = static_cast<GLsizei>(vertices.size());
  bytes_ = vertices.size() * sizeof(GpuVertex);
  if (path == DrawPath::Elements) {
    // Uploaded through GL_ARRAY_BUFFER: binding GL_ELEMENT_ARRAY_BUFFER here would rebind the index
    // buffer of whatever VAO is bound (another case's), and buffers are typeless anyway.
    glGenBuffers(1, &indices_);
    glBindBuffer(GL_ARRAY_BUFFER, indices_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * 4), indices.data(), GL_STATIC_DRAW);
    index_count_ = static_cast<GLsizei>(indices.size());
    bytes_ += indices.size() * 4;
  }
  glGenBuffers(1, &materials_);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, materials_);
  glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(materials.size() * sizeof(GpuMaterial)), materials.data(), GL_STATIC_DRAW);
  glFinish();
  upload_ms_ = ms_since(t0);
  if (glGetError() == GL_OUT_OF_MEMORY) throw std::runtime_error("GL out of memory uploading " + std::to_string(bytes_) + " bytes");
}

GpuGeometry::~GpuGeometry() {
  glDeleteBuffers(1, &vertices_);
  if (indices_) glDeleteBuffers(1, &indices_);
  glDeleteBuffers(1, &materials_);
}

void GpuGeometry::bind_attributes(GLuint vao, unsigned mask) const {
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vertices_);
  const GLsizei stride = sizeof(GpuVertex);
  auto floats = [&](Attribute a, int n, size_t offset) {
    if (!(mask & (1u << a))) return;
    glEnableVertexAttribArray(a);
    glVertexAttribPointer(a, n, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offset));
  };
  floats(kPosition, 3, offsetof(GpuVertex, position));
  floats(kNormal, 3, offsetof(GpuVertex, normal));
  floats(kUv, 2, offsetof(GpuVertex, uv));
  floats(kChartUv, 2, offsetof(GpuVertex, chart_uv));
  if (mask & kUseObject) {
    glEnableVertexAttribArray(kObject);
    glVertexAttribIPointer(kObject, 1, GL_UNSIGNED_INT, stride, reinterpret_cast<const void*>(offsetof(GpuVertex, object)));
  }
  if (indices_) glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_);
  glBindVertexArray(0);
}

void GpuGeometry::bind_materials() const { glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kMaterialsBinding, materials_); }

void GpuGeometry::draw() const {
  if (path_ == DrawPath::Arrays)
    glDrawArrays(GL_TRIANGLES, 0, vertex_count_);
  else
    glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
}

GpuLights::GpuLights(const std::vector<Light>& lights) : count_(static_cast<int>(lights.size())) {
  std::vector<GpuLight> data;
  for (const auto& l : lights) {
    bool point = l.type == Light::Type::Point;
    any_directional_ = any_directional_ || !point;
    data.push_back(GpuLight{{l.position.x, l.position.y, l.position.z, point ? 1.0f : 0.0f},
                            {l.attenuation.x, l.attenuation.y, l.attenuation.z, 0},
                            {l.ambient.x, l.ambient.y, l.ambient.z, 0},
                            {l.diffuse.x, l.diffuse.y, l.diffuse.z, 0},
                            {l.specular.x, l.specular.y, l.specular.z, 0}});
  }
  auto t0 = std::chrono::steady_clock::now();
  glGenBuffers(1, &buffer_);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffer_);
  glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(std::max<size_t>(1, data.size()) * sizeof(GpuLight)),
               data.empty() ? nullptr : data.data(), GL_STATIC_DRAW);
  glFinish();
  upload_ms_ = ms_since(t0);
}

GpuLights::~GpuLights() { glDeleteBuffers(1, &buffer_); }

void GpuLights::bind() const { glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kLightsBinding, buffer_); }

glm::mat4 view_projection(const Camera& c, int width, int height) {
  glm::mat4 view = glm::lookAt(c.position, c.target, c.up);
  glm::mat4 proj = glm::perspective(glm::radians(c.fov_y_degrees), static_cast<float>(width) / static_cast<float>(height), c.near_plane, c.far_plane);
  return proj * view;
}

}  // namespace shadebench
