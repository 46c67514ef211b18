#include "harness/gl/gpu_scene.h"

#include <chrono>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "harness/core/input_error.h"
#include "harness/core/reference/mesh_caster.h"
#include "scenes/trap_checks.h"

namespace shadebench {
namespace {
// Vertex data is stored attribute by attribute (one tightly packed block each) in one buffer: a
// variant that reads only positions and normals fetches 24 bytes a vertex, not the whole 44.
struct AttributeBlocks {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> uvs, chart_uvs;
  std::vector<uint32_t> objects;
  void reserve(size_t n) { positions.reserve(n), normals.reserve(n), uvs.reserve(n), chart_uvs.reserve(n), objects.reserve(n); }
  glm::dvec3 frame_origin{0.0};
  void add(const SceneObject& o, uint32_t i, uint32_t object) {
    const Mesh& m = o.mesh;
    positions.push_back(glm::vec3(o.origin - frame_origin + glm::dvec3(m.positions[i])));
    normals.push_back(m.normals[i]);
    uvs.push_back(m.uvs.empty() ? glm::vec2(0.0f) : m.uvs[i]);
    chart_uvs.push_back(m.chart_uvs.empty() ? glm::vec2(0.0f) : m.chart_uvs[i]);
    objects.push_back(object);
  }
};
constexpr size_t kBytesPerVertex = 12 + 12 + 8 + 8 + 4;

static_assert(sizeof(GpuLight) == 64, "GpuLight layout");  // 1024 lights fill the guaranteed 64 KiB block

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::vector<float> material_block(const Scene& scene, const std::vector<float>& shininess) {
  std::vector<float> block;
  block.reserve(scene.objects.size() * 12);
  for (size_t o = 0; o < scene.objects.size(); ++o) {
    const Material& m = scene.objects[o].material;
    const float layer = static_cast<float>(scene.albedo_layer(m) + 1);  // ambient.w: the albedo's layer + 1 (0: none)
    const float s = shininess.empty() ? m.shininess : shininess[o];
    block.insert(block.end(), {m.ambient.x, m.ambient.y, m.ambient.z, layer, m.diffuse.x, m.diffuse.y, m.diffuse.z, 0.0f, m.specular.x,
                               m.specular.y, m.specular.z, s});
  }
  return block;
}

GpuGeometry::GpuGeometry(const Scene& scene, DrawPath path, const glm::dvec3& frame_origin) : path_(path), frame_origin_(frame_origin) {
  AttributeBlocks v;
  v.frame_origin = frame_origin;
  std::vector<uint32_t> indices;
  object_count_ = static_cast<int>(scene.objects.size());
  triangles_ = scene.triangle_count();
  // Twice the rule's length: the GPU's interpolation must not reach the trap the check ruled out.
  normals_can_vanish_ = shadebench::normals_can_vanish(scene, 2.0 * kMinInterpolatedNormalLength);
  if (path == DrawPath::Arrays) {
    v.reserve(triangles_ * 3);
    for (size_t o = 0; o < scene.objects.size(); ++o) {
      object_first_.push_back(static_cast<GLint>(v.positions.size()));
      for (uint32_t i : scene.objects[o].mesh.indices) v.add(scene.objects[o], i, static_cast<uint32_t>(o));
      object_size_.push_back(static_cast<GLsizei>(v.positions.size()) - object_first_.back());
    }
  } else {
    v.reserve(scene.vertex_count());
    indices.reserve(triangles_ * 3);
    for (size_t o = 0; o < scene.objects.size(); ++o) {
      const Mesh& m = scene.objects[o].mesh;
      uint32_t base = static_cast<uint32_t>(v.positions.size());
      for (uint32_t i = 0; i < m.positions.size(); ++i) v.add(scene.objects[o], i, static_cast<uint32_t>(o));
      object_first_.push_back(static_cast<GLint>(indices.size()));
      for (uint32_t i : m.indices) indices.push_back(base + i);
      object_size_.push_back(static_cast<GLsizei>(m.indices.size()));
    }
  }
  glFinish();
  auto t0 = std::chrono::steady_clock::now();
  const size_t n = v.positions.size();
  vertex_count_ = static_cast<GLsizei>(n);
  bytes_ = n * kBytesPerVertex;
  offsets_[kPosition] = 0;
  offsets_[kNormal] = n * 12;
  offsets_[kUv] = n * 24;
  offsets_[kChartUv] = n * 32;
  offsets_[kObject] = n * 40;
  glGenBuffers(1, &vertices_);
  glBindBuffer(GL_ARRAY_BUFFER, vertices_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes_), nullptr, GL_STATIC_DRAW);
  glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(offsets_[kPosition]), static_cast<GLsizeiptr>(n * 12), v.positions.data());
  glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(offsets_[kNormal]), static_cast<GLsizeiptr>(n * 12), v.normals.data());
  glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(offsets_[kUv]), static_cast<GLsizeiptr>(n * 8), v.uvs.data());
  glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(offsets_[kChartUv]), static_cast<GLsizeiptr>(n * 8), v.chart_uvs.data());
  glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(offsets_[kObject]), static_cast<GLsizeiptr>(n * 4), v.objects.data());
  if (path == DrawPath::Elements) {
    // Uploaded through GL_ARRAY_BUFFER: binding GL_ELEMENT_ARRAY_BUFFER here would rebind the index
    // buffer of whatever VAO is bound (another case's), and buffers are typeless anyway.
    glGenBuffers(1, &indices_);
    glBindBuffer(GL_ARRAY_BUFFER, indices_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * 4), indices.data(), GL_STATIC_DRAW);
    index_count_ = static_cast<GLsizei>(indices.size());
    bytes_ += indices.size() * 4;
  }
  const std::vector<float> materials = material_block(scene);
  glGenBuffers(1, &materials_);
  glBindBuffer(GL_UNIFORM_BUFFER, materials_);
  glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(materials.size() * sizeof(float)), materials.data(), GL_STATIC_DRAW);
  if (!scene.albedo.empty()) {
    // Decoded on the CPU and filtered as linear floats, as the reference does: a driver's own sRGB8
    // decoding is approximate, which would show up as shading error. One layer per texture.
    const int w = scene.albedo[0]->width, h = scene.albedo[0]->height, layers = static_cast<int>(scene.albedo.size());
    glGenTextures(1, &albedo_);
    glBindTexture(GL_TEXTURE_2D_ARRAY, albedo_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexStorage3D(GL_TEXTURE_2D_ARRAY, 1, GL_RGB32F, w, h, layers);
    for (int l = 0; l < layers; ++l)
      glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, l, w, h, 1, GL_RGB, GL_FLOAT, scene.albedo[static_cast<size_t>(l)]->linear.data());
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);  // no mipmaps (docs/design.md, Scenes)
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_REPEAT);
    texture_bytes_ = static_cast<size_t>(w) * h * 12 * static_cast<size_t>(layers);
  }
  glFinish();
  upload_ms_ = ms_since(t0);
  if (glGetError() == GL_OUT_OF_MEMORY) throw std::runtime_error("GL out of memory uploading " + std::to_string(bytes_) + " bytes");
}

GpuGeometry::~GpuGeometry() {
  glDeleteBuffers(1, &vertices_);
  if (indices_) glDeleteBuffers(1, &indices_);
  glDeleteBuffers(1, &materials_);
  if (albedo_) glDeleteTextures(1, &albedo_);
}

void GpuGeometry::bind_attributes(GLuint vao, unsigned mask) const {
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vertices_);
  auto floats = [&](Attribute a, int n) {
    if (!(mask & (1u << a))) return;
    glEnableVertexAttribArray(a);
    glVertexAttribPointer(a, n, GL_FLOAT, GL_FALSE, 0, reinterpret_cast<const void*>(offsets_[a]));
  };
  floats(kPosition, 3);
  floats(kNormal, 3);
  floats(kUv, 2);
  floats(kChartUv, 2);
  if (mask & kUseObject) {
    glEnableVertexAttribArray(kObject);
    glVertexAttribIPointer(kObject, 1, GL_UNSIGNED_INT, 0, reinterpret_cast<const void*>(offsets_[kObject]));
  }
  if (indices_) glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_);
  glBindVertexArray(0);
}

void GpuGeometry::bind_materials() const {
  glBindBufferBase(GL_UNIFORM_BUFFER, kMaterialsBinding, materials_);
  if (albedo_) {
    glActiveTexture(GL_TEXTURE0 + kAlbedoUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, albedo_);
  }
}

void GpuGeometry::draw() const {
  if (path_ == DrawPath::Arrays)
    glDrawArrays(GL_TRIANGLES, 0, vertex_count_);
  else
    glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
}

glm::vec4 gpu_light_position(const Light& l, const glm::dvec3& frame_origin) {
  if (l.type == Light::Type::Directional) return glm::vec4(glm::vec3(l.position), -1.0f);
  const float inv_range2 = l.range > 0.0 ? static_cast<float>(1.0 / (l.range * l.range)) : 0.0f;
  return glm::vec4(glm::vec3(l.position - frame_origin), inv_range2);
}

SceneGpu::SceneGpu(const Scene& s, const std::vector<Light>& case_lights, const GpuGeometry& g, const GpuLights& gpu_lights, Size size,
                   const RenderSwitches& sw, const CaseChoices& ch)
    : scene(s),
      light_list(case_lights),
      geometry(g),
      lights(gpu_lights),
      view_projection(shadebench::view_projection(s.camera, size.width, size.height, g.frame_origin())),
      frame_origin(g.frame_origin()),
      switches(sw),
      choices(ch) {}

glm::dvec3 frame_origin(const Scene& scene, bool camera_relative) { return camera_relative ? scene.camera.position : glm::dvec3(0.0); }

GpuLight gpu_light(const Light& l, const glm::dvec3& frame_origin) {
  const glm::vec4 p = gpu_light_position(l, frame_origin);
  return GpuLight{{p.x, p.y, p.z, p.w},
                  {l.ambient.x, l.ambient.y, l.ambient.z, l.attenuation.x},
                  {l.diffuse.x, l.diffuse.y, l.diffuse.z, l.attenuation.y},
                  {l.specular.x, l.specular.y, l.specular.z, l.attenuation.z}};
}

GpuLights::GpuLights(const std::vector<Light>& lights, const glm::dvec3& frame_origin) : count_(static_cast<int>(lights.size())) {
  std::vector<GpuLight> data;
  for (const auto& l : lights) {
    any_directional_ = any_directional_ || l.type == Light::Type::Directional;
    any_ranged_ = any_ranged_ || (l.type == Light::Type::Point && l.range > 0.0);
    data.push_back(gpu_light(l, frame_origin));
  }
  auto t0 = std::chrono::steady_clock::now();
  glGenBuffers(1, &buffer_);
  glBindBuffer(GL_UNIFORM_BUFFER, buffer_);
  glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(std::max<size_t>(1, data.size()) * sizeof(GpuLight)),
               data.empty() ? nullptr : data.data(), GL_STATIC_DRAW);
  glFinish();
  upload_ms_ = ms_since(t0);
}

GpuLights::~GpuLights() { glDeleteBuffers(1, &buffer_); }

void GpuLights::bind() const { glBindBufferBase(GL_UNIFORM_BUFFER, kLightsBinding, buffer_); }

glm::mat4 view_projection(const Camera& c, int width, int height, const glm::dvec3& frame_origin) {
  // Built in double from the frame's coordinates, then rounded once.
  glm::dmat4 view = glm::lookAt(c.position - frame_origin, c.target - frame_origin, c.up);
  glm::dmat4 proj = glm::perspective(glm::radians(static_cast<double>(c.fov_y_degrees)), static_cast<double>(width) / height,
                                     static_cast<double>(c.near_plane), static_cast<double>(c.far_plane));
  return glm::mat4(proj * view);
}

}  // namespace shadebench
