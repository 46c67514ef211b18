#include "variants/common/program_variant.h"

#include <cstdio>
#include <cstring>

#include <glm/gtc/type_ptr.hpp>

#include "scenes/generators.h"
#include "scenes/trap_checks.h"

namespace shadebench {
namespace {
// %.9g round-trips a float exactly, so a folded value is the value the buffer would hold.
std::string vec4_literal(const glm::vec3& v, float w) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "vec4(%.9g, %.9g, %.9g, %.9g)", v.x, v.y, v.z, w);
  return buf;
}

std::string lights_literal(const std::vector<Light>& lights, const glm::dvec3& frame_origin) {
  std::string list;
  for (const Light& l : lights) {
    const glm::vec4 p = gpu_light_position(l, frame_origin);
    list += std::string(list.empty() ? "" : ", ") + "Light(" + vec4_literal(glm::vec3(p), p.w) + ", " +
            vec4_literal(l.ambient, l.attenuation.x) + ", " + vec4_literal(l.diffuse, l.attenuation.y) + ", " +
            vec4_literal(l.specular, l.attenuation.z) + ")";
  }
  return list;
}

std::string materials_literal(const Scene& scene) {
  std::string list;
  for (const SceneObject& o : scene.objects) {
    const Material& m = o.material;
    list += std::string(list.empty() ? "" : ", ") + "Material(" + vec4_literal(m.ambient, m.albedo_path.empty() ? 0.0f : 1.0f) +
            ", " + vec4_literal(m.diffuse, 0.0f) + ", " + vec4_literal(m.specular, m.shininess) + ")";
  }
  return list;
}

struct GpuFrame {  // std140 FrameBlock of variants/common/scene.glsl
  float view_projection[16];
  float camera_position[3];
  float min_light_distance;
  float global_ambient[3];
  float pad;
};
static_assert(sizeof(GpuFrame) == 96, "FrameBlock layout");
}  // namespace

ProgramVariant::~ProgramVariant() {
  if (vao_) glDeleteVertexArrays(1, &vao_);
  if (frame_block_) glDeleteBuffers(1, &frame_block_);
}

void ProgramVariant::prepare(const SceneGpu& scene, PrepareStats& stats) {
  scene_ = &scene;
  cull_ = scene.scene.cull_back_faces;
  ShaderDefines defines = {{"NUM_LIGHTS", std::to_string(scene.lights.count())},
                           {"NUM_OBJECTS", std::to_string(scene.geometry.object_count())}};
  if (scene.lights.any_directional()) defines.push_back({"HAS_DIRECTIONAL_LIGHTS", "1"});
  if (scene.lights.any_ranged()) defines.push_back({"HAS_LIGHT_RANGES", "1"});
  if (scene.geometry.has_albedo()) defines.push_back({"HAS_ALBEDO", "1"});
  // The guards of traps the scene can reach (--guards auto), or all of them: each is work a scene
  // without its trap does not need (docs/benchmarks.md measures them).
  const Scene& s = scene.scene;
  // The margin covers float's error in the GPU's frame (1e-5 of its distance from the scene, and more).
  const Bounds b = scene_bounds(s);
  const double margin = 2.0 * s.min_light_distance + 1e-5 * (glm::length(scene.frame_origin - b.center()) +
                                                             glm::length(s.camera.position - b.center()) + b.radius());
  if (scene.all_guards || lights_can_reach_surfaces(s, scene.light_list, margin)) {
    defines.push_back({"GUARD_MIN_LIGHT_DISTANCE", "1"});
    stats.guards += "min-light-distance;";
  }
  if (scene.all_guards || scene.geometry.normals_can_vanish()) {
    defines.push_back({"GUARD_VANISHING_NORMALS", "1"});
    stats.guards += "vanishing-normals;";
  }
  if (!stats.guards.empty()) stats.guards.pop_back();
  // --specialize constant folds every light's and material's value into the program; `uniform` (the
  // default) reads them from the blocks, so that its defines carry counts and feature flags only.
  if (reads_lights() && scene.specialization == Specialization::Constant) {
    if (!scene.light_list.empty()) defines.push_back({"LIGHTS_CONSTANT", lights_literal(scene.light_list, scene.frame_origin)});
    defines.push_back({"MATERIALS_CONSTANT", materials_literal(s)});
  }
  add_defines(scene, defines);

  ProgramCache::Lookup timed = build_program(scene.programs, vert_, frag_, defines);
  ShaderDefines scored_defines = defines;
  scored_defines.push_back({"WRITE_OBJECT_ID", "1"});
  ProgramCache::Lookup scored = build_program(scene.programs, vert_, frag_, scored_defines);
  timed_ = timed.program, scored_ = scored.program;
  stats.compile_ms = timed.compile_ms;  // the timed program's; 0 when the cache had it
  stats.programs_cached = timed.hit && scored.hit;

  const glm::vec3 eye(scene.scene.camera.position - scene.frame_origin);
  GpuFrame frame{};
  std::memcpy(frame.view_projection, glm::value_ptr(scene.view_projection), sizeof frame.view_projection);
  std::memcpy(frame.camera_position, glm::value_ptr(eye), sizeof frame.camera_position);
  frame.min_light_distance = static_cast<float>(s.min_light_distance);
  std::memcpy(frame.global_ambient, glm::value_ptr(s.global_ambient), sizeof frame.global_ambient);
  glGenBuffers(1, &frame_block_);
  glBindBuffer(GL_UNIFORM_BUFFER, frame_block_);
  glBufferData(GL_UNIFORM_BUFFER, sizeof frame, &frame, GL_STATIC_DRAW);
  if (scene.geometry.has_albedo()) attributes_ |= kUseUv;
  glGenVertexArrays(1, &vao_);
  // A single-object scene compiles the object index away (variants/common/object_vert.glsl).
  scene.geometry.bind_attributes(vao_, scene.geometry.object_count() > 1 ? attributes_ : attributes_ & ~kUseObject);
  prepare_extra(scene, stats);
}

void ProgramVariant::draw(Pass pass, int /*frame_index*/) {
  glUseProgram(pass == Pass::Timed ? timed_->id() : scored_->id());
  glBindVertexArray(vao_);
  glBindBufferBase(GL_UNIFORM_BUFFER, kFrameBinding, frame_block_);
  scene_->lights.bind();
  scene_->geometry.bind_materials();
  bind_extra();
  glEnable(GL_DEPTH_TEST);
  if (cull_) glEnable(GL_CULL_FACE); else glDisable(GL_CULL_FACE);
  scene_->geometry.draw();
}

}  // namespace shadebench
