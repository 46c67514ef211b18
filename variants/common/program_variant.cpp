#include "variants/common/program_variant.h"

#include <chrono>
#include <cstdio>

#include <glm/gtc/type_ptr.hpp>

#include "scenes/generators.h"
#include "scenes/trap_checks.h"

namespace shadebench {
namespace {
constexpr size_t kMaxConstantLights = 8;  // beyond this the constant array costs compile time for little
}  // namespace

ProgramVariant::~ProgramVariant() {
  if (vao_) glDeleteVertexArrays(1, &vao_);
}

void ProgramVariant::prepare(const SceneGpu& scene, PrepareStats& stats) {
  scene_ = &scene;
  cull_ = scene.scene.cull_back_faces;
  ShaderDefines defines = {{"NUM_LIGHTS", std::to_string(scene.lights.count())},
                           {"NUM_OBJECTS", std::to_string(scene.geometry.object_count())}};
  if (scene.lights.any_directional()) defines.push_back({"HAS_DIRECTIONAL_LIGHTS", "1"});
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
  if (scene.light_list.size() <= kMaxConstantLights) {
    std::string list;
    auto v4 = [](const glm::vec3& v, float w) {
      char buf[160];  // %.9g round-trips a float exactly
      std::snprintf(buf, sizeof buf, "vec4(%.9g, %.9g, %.9g, %.9g)", v.x, v.y, v.z, w);
      return std::string(buf);
    };
    for (const Light& l : scene.light_list) {
      const glm::vec4 p = gpu_light_position(l, scene.frame_origin);
      list += std::string(list.empty() ? "" : ", ") + "Light(" + v4(glm::vec3(p), p.w) + ", " +
              v4(l.ambient, l.attenuation.x) + ", " + v4(l.diffuse, l.attenuation.y) + ", " + v4(l.specular, l.attenuation.z) + ")";
    }
    defines.push_back({"LIGHTS_CONSTANT", list});
  }
  if (scene.scene.objects.size() == 1) {
    const Material& m = scene.scene.objects[0].material;
    auto vec3_literal = [](const glm::vec3& v) {
      char buf[128];  // %.9g round-trips a float exactly
      std::snprintf(buf, sizeof buf, "vec3(%.9g, %.9g, %.9g)", v.x, v.y, v.z);
      return std::string(buf);
    };
    char shininess[32];
    std::snprintf(shininess, sizeof shininess, "%.9g", m.shininess);
    defines.insert(defines.end(), {{"MATERIAL_CONSTANT", "1"}, {"MATERIAL_AMBIENT", vec3_literal(m.ambient)},
                                   {"MATERIAL_TEXTURED", m.albedo_path.empty() ? "0.0" : "1.0"},
                                   {"MATERIAL_DIFFUSE", vec3_literal(m.diffuse)}, {"MATERIAL_SPECULAR", vec3_literal(m.specular)},
                                   {"MATERIAL_SHININESS", shininess}});
  }
  add_defines(scene, defines);

  glFinish();
  auto t0 = std::chrono::steady_clock::now();
  timed_ = ShaderProgram(vert_, frag_, defines);
  glFinish();
  stats.compile_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ShaderDefines scored_defines = defines;
  scored_defines.push_back({"WRITE_OBJECT_ID", "1"});
  scored_ = ShaderProgram(vert_, frag_, scored_defines);

  for (const ShaderProgram* p : {&timed_, &scored_}) {
    glUseProgram(p->id());
    glUniformMatrix4fv(p->uniform("u_view_projection"), 1, GL_FALSE, glm::value_ptr(scene.view_projection));
    const glm::vec3 eye(scene.scene.camera.position - scene.frame_origin);
    glUniform3fv(p->uniform("u_camera_position"), 1, glm::value_ptr(eye));
    glUniform1f(p->uniform("u_min_light_distance"), static_cast<float>(scene.scene.min_light_distance));
    glUniform3fv(p->uniform("u_global_ambient"), 1, glm::value_ptr(scene.scene.global_ambient));
    set_uniforms(*p);
  }
  glUseProgram(0);
  if (scene.geometry.has_albedo()) attributes_ |= kUseUv;
  glGenVertexArrays(1, &vao_);
  // A single-object scene compiles the object index away (variants/common/object_vert.glsl).
  scene.geometry.bind_attributes(vao_, scene.geometry.object_count() > 1 ? attributes_ : attributes_ & ~kUseObject);
  prepare_extra(scene, stats);
}

void ProgramVariant::draw(Pass pass, int /*frame_index*/) {
  glUseProgram(pass == Pass::Timed ? timed_.id() : scored_.id());
  glBindVertexArray(vao_);
  scene_->lights.bind();
  scene_->geometry.bind_materials();
  bind_extra();
  glEnable(GL_DEPTH_TEST);
  if (cull_) glEnable(GL_CULL_FACE); else glDisable(GL_CULL_FACE);
  scene_->geometry.draw();
}

}  // namespace shadebench
