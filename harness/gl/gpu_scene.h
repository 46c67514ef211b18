#pragma once
// A scene's GL buffers, shared by every variant of a case: the vertex buffer (unindexed or indexed),
// per-object materials and the lights, as uniform blocks whose std140 layouts
// variants/common/scene.glsl mirrors.
#include <cstdint>
#include <string>
#include <vector>

#include <glad/gl.h>
#include <glm/glm.hpp>

#include "harness/core/gl_choices.h"
#include "harness/core/image.h"
#include "harness/core/render_switches.h"
#include "scenes/scene.h"

namespace shadebench {

class ProgramCache;
class BlobCache;

// Uniform block binding points: the lights, the materials, the case's camera and constants.
constexpr GLuint kLightsBinding = 0, kMaterialsBinding = 1, kFrameBinding = 2;
constexpr GLuint kAlbedoUnit = 1;  // texture unit of the albedo (unit 0 is the lightmap's)

// The MaterialBlock's std140 contents (three vec4 per object: Ma and the albedo layer + 1, Md, Ms and s);
// `shininess`, when not empty, replaces each object's s (the matched Phong exponents).
std::vector<float> material_block(const Scene& scene, const std::vector<float>& shininess = {});

class GpuGeometry {
 public:
  // Positions reach the GPU as float(origin + p - frame_origin), subtracted in double.
  GpuGeometry(const Scene& scene, DrawPath path, const glm::dvec3& frame_origin);
  const glm::dvec3& frame_origin() const { return frame_origin_; }
  ~GpuGeometry();
  GpuGeometry(const GpuGeometry&) = delete;
  GpuGeometry& operator=(const GpuGeometry&) = delete;

  // Points the attributes in `mask` of `vao` at this geometry (a variant enables only what it reads).
  void bind_attributes(GLuint vao, unsigned mask) const;
  void bind_materials() const;  // and the albedo texture, if the scene has one
  bool has_albedo() const { return albedo_ != 0; }
  size_t texture_bytes() const { return texture_bytes_; }
  void draw() const;  // with a VAO from bind_attributes bound
  // Object o's part of the draw: its first vertex (arrays) or index (elements) and how many.
  GLint object_first(int o) const { return object_first_[static_cast<size_t>(o)]; }
  GLsizei object_size(int o) const { return object_size_[static_cast<size_t>(o)]; }

  double upload_ms() const { return upload_ms_; }
  size_t bytes() const { return bytes_; }
  size_t triangles() const { return triangles_; }
  int object_count() const { return object_count_; }
  // Some triangle's interpolated normal can come near zero length (its guard is then compiled in).
  bool normals_can_vanish() const { return normals_can_vanish_; }
  DrawPath path() const { return path_; }

 private:
  DrawPath path_;
  glm::dvec3 frame_origin_;
  GLuint vertices_ = 0, indices_ = 0, materials_ = 0, albedo_ = 0;
  size_t texture_bytes_ = 0;
  GLsizei vertex_count_ = 0, index_count_ = 0;
  size_t offsets_[5] = {0, 0, 0, 0, 0};  // byte offset of each attribute's block
  std::vector<GLint> object_first_;
  std::vector<GLsizei> object_size_;
  size_t bytes_ = 0, triangles_ = 0;
  int object_count_ = 0;
  bool normals_can_vanish_ = false;
  double upload_ms_ = 0.0;
};

// A light as the blocks hold it (std140, four vec4: variants/common/scene.glsl's Light).
struct GpuLight {
  float position[4];     // w >= 0 point (1 / R^2, 0 without a range), -1 directional (xyz towards the light)
  float ambient_k0[4];   // La, k0
  float diffuse_k1[4];   // Ld, k1
  float specular_k2[4];  // Ls, k2
};
GpuLight gpu_light(const Light& l, const glm::dvec3& frame_origin);

class GpuLights {
 public:
  GpuLights(const std::vector<Light>& lights, const glm::dvec3& frame_origin);
  ~GpuLights();
  GpuLights(const GpuLights&) = delete;
  GpuLights& operator=(const GpuLights&) = delete;
  void bind() const;
  int count() const { return count_; }
  bool any_directional() const { return any_directional_; }
  bool any_ranged() const { return any_ranged_; }  // some point light has a range (its window is compiled in)
  double upload_ms() const { return upload_ms_; }

 private:
  GLuint buffer_ = 0;
  int count_ = 0;
  bool any_directional_ = false, any_ranged_ = false;
  double upload_ms_ = 0.0;
};

// What a case chooses on its sweep axes beyond scene, triangles, lights and size.
struct CaseChoices {
  Specialization specialization = Specialization::Uniform;
  double lightmap_density = kDefaultLightmapDensity;  // texels per world unit of a lightmap's atlas
};

// Everything a variant reads of the scene on the GPU, plus the camera and the run's switches.
struct SceneGpu {
  // The camera's matrix for a `size` target, in the geometry's frame.
  SceneGpu(const Scene& scene, const std::vector<Light>& lights, const GpuGeometry& geometry, const GpuLights& gpu_lights, Size size,
           const RenderSwitches& switches, const CaseChoices& choices);
  const Scene& scene;                    // geometry, materials, camera, G (its `lights` unused)
  const std::vector<Light>& light_list;  // this case's lights (world coordinates)
  const GpuGeometry& geometry;
  const GpuLights& lights;
  glm::mat4 view_projection;  // from the frame's coordinates
  glm::dvec3 frame_origin;    // what was subtracted from every position on the GPU
  RenderSwitches switches;
  CaseChoices choices;
  ProgramCache* programs = nullptr;  // programs shared across cases (null: each case compiles its own)
  bool timed_pass = true;            // false: only the scored pass is drawn (its programs alone are built)
  BlobCache* bakes = nullptr;        // the run's cache of baked lightmaps (null: every case bakes)
};

// The GPU's coordinate frame: the eye when positions are camera-relative (the default), so that a
// scene far from the origin renders like one at it; the world origin with --no-camera-relative.
glm::dvec3 frame_origin(const Scene& scene, bool camera_relative);
// A light's position as the GPU sees it: w >= 0 point (xyz in the frame, w = 1 / R^2 or 0 without a
// range), w = -1 directional (xyz towards the light).
glm::vec4 gpu_light_position(const Light& l, const glm::dvec3& frame_origin);
glm::mat4 view_projection(const Camera& camera, int width, int height, const glm::dvec3& frame_origin);

}  // namespace shadebench
