#include "variants/common/program_variant.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <stdexcept>

#include <glm/gtc/type_ptr.hpp>

#include "scenes/generators.h"
#include "scenes/light_culling.h"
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

std::string materials_literal(const Scene& scene, const std::vector<float>& shininess) {
  std::string list;
  const std::vector<float> block = material_block(scene, shininess);
  for (size_t o = 0; o < scene.objects.size(); ++o) {
    const float* v = &block[o * 12];
    list += std::string(list.empty() ? "" : ", ") + "Material(" + vec4_literal(glm::vec3(v[0], v[1], v[2]), v[3]) + ", " +
            vec4_literal(glm::vec3(v[4], v[5], v[6]), v[7]) + ", " + vec4_literal(glm::vec3(v[8], v[9], v[10]), v[11]) + ")";
  }
  return list;
}

struct GpuFrame {  // std140 FrameBlock of variants/common/scene.glsl
  float view_projection[16];
  float camera_position[3];
  float min_light_distance;
  float global_ambient[3];
  float pad;
  float view_back[3];  // unit, from the target towards the camera: the infinite viewer's E
  float pad2;
};
static_assert(sizeof(GpuFrame) == 112, "FrameBlock layout");
}  // namespace

std::string varying_budget_reason(size_t lights, double per_light, size_t fixed) {
  GLint vectors = 15;  // GL 4.5's guaranteed minimum
  glGetIntegerv(GL_MAX_VARYING_VECTORS, &vectors);
  const size_t need = fixed + static_cast<size_t>(std::ceil(per_light * static_cast<double>(lights)));
  if (need <= static_cast<size_t>(vectors)) return {};
  return std::to_string(lights) + " lights need " + std::to_string(need) + " varying vectors, more than this GL's " +
         std::to_string(vectors) + " (GL_MAX_VARYING_VECTORS)";
}

std::string ProgramVariant::unsupported_reason(const Scene&, size_t lights) const {
  return spec_.varyings_per_light > 0 ? varying_budget_reason(lights, spec_.varyings_per_light, spec_.fixed_varyings) : std::string();
}

ProgramVariant::~ProgramVariant() {
  if (vao_) glDeleteVertexArrays(1, &vao_);
  if (frame_block_) glDeleteBuffers(1, &frame_block_);
  if (culled_lights_buffer_) glDeleteBuffers(1, &culled_lights_buffer_);
  if (own_materials_) glDeleteBuffers(1, &own_materials_);
}

// Which objects are drawn (frustum culling), by which lights (light culling), with which programs:
// one program per distinct light count, each compiled once through the cache.
void ProgramVariant::plan_draws(const SceneGpu& scene, const ShaderDefines& defines, PrepareStats& stats) {
  const int objects = scene.geometry.object_count();
  const size_t all = scene.light_list.size();
  const std::vector<BoundingSphere> bounds = object_bounds(scene.scene);
  std::vector<int> visible;
  for (int o = 0; o < objects; ++o) {
    const BoundingSphere& b = bounds[static_cast<size_t>(o)];
    if (!scene.switches.frustum_cull || sphere_in_view(glm::dmat4(scene.view_projection), b.center - scene.frame_origin, b.radius))
      visible.push_back(o);
  }
  // Light culling needs the lights in a buffer (uniform) and a program that reads them.
  const bool can_cull = scene.switches.cull_lights && reads_lights() && scene.choices.specialization == Specialization::Uniform;
  const auto lists = light_lists(scene.scene, bounds, scene.light_list, can_cull);
  culled_lights_ = false;
  for (int o : visible) culled_lights_ = culled_lights_ || lists[static_cast<size_t>(o)].size() < all;
  whole_scene_ = !culled_lights_ && visible.size() == static_cast<size_t>(objects);
  stats.lights_per_object.assign(static_cast<size_t>(objects), reads_lights() ? static_cast<uint32_t>(all) : 0u);
  batches_.clear();
  if (culled_lights_)
    plan_culled_batches(scene, visible, lists, defines, stats);
  else
    plan_one_batch(scene, visible, defines, stats);
  note_draws(visible, objects, can_cull, stats);
}

// The timed and the scored program (the latter also writes object ids); only the scored one where the
// case is never timed (SceneGpu::timed_pass), whose compile time then is the case's.
ProgramVariant::Batch ProgramVariant::build_batch(const SceneGpu& scene, const ShaderDefines& defines, PrepareStats& stats) const {
  Batch b;
  ShaderDefines scored_defines = defines;
  scored_defines.push_back({"WRITE_OBJECT_ID", "1"});
  const ProgramCache::Lookup scored = build_program(scene.programs, spec_.vert, spec_.frag, scored_defines);
  b.scored = scored.program;
  stats.programs += 1, stats.programs_from_cache += size_t(scored.hit);
  if (!scene.timed_pass) {
    stats.compile_ms += scored.compile_ms;
    return b;
  }
  const ProgramCache::Lookup timed = build_program(scene.programs, spec_.vert, spec_.frag, defines);
  b.timed = timed.program;
  stats.compile_ms += timed.compile_ms;  // the timed programs'; 0 for what the cache had
  stats.programs += 1, stats.programs_from_cache += size_t(timed.hit);
  return b;
}

// Every light for every drawn object: one program, one (multi-)draw.
void ProgramVariant::plan_one_batch(const SceneGpu& scene, const std::vector<int>& visible, const ShaderDefines& defines,
                                    PrepareStats& stats) {
  const GpuGeometry& g = scene.geometry;
  batches_.push_back(build_batch(scene, defines, stats));
  visible_first_.clear(), visible_count_.clear(), visible_offsets_.clear();
  for (int o : visible) {
    visible_first_.push_back(g.object_first(o)), visible_count_.push_back(g.object_size(o));
    visible_offsets_.push_back(reinterpret_cast<const void*>(static_cast<uintptr_t>(g.object_first(o)) * 4u));
  }
}

// A batch per light count; each object's lights packed from an offset the driver accepts.
void ProgramVariant::plan_culled_batches(const SceneGpu& scene, const std::vector<int>& visible,
                                         const std::vector<std::vector<uint32_t>>& lists, const ShaderDefines& defines,
                                         PrepareStats& stats) {
  const GpuGeometry& g = scene.geometry;
  GLint align = 256;
  glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &align);
  const size_t step = static_cast<size_t>(std::max(align, 1));
  std::map<size_t, std::vector<int>> by_count;  // light count -> objects
  for (int o : visible) by_count[lists[static_cast<size_t>(o)].size()].push_back(o);
  std::vector<unsigned char> packed;
  for (const auto& [n, members] : by_count) {
    ShaderDefines d = defines;
    d[0].second = std::to_string(n);  // NUM_LIGHTS: what this batch's objects are reached by
    Batch b = build_batch(scene, d, stats);
    for (int o : members) {
      ObjectDraw od;
      od.first = g.object_first(o), od.count = g.object_size(o);
      const size_t offset = (packed.size() + step - 1) / step * step;
      packed.resize(offset + n * sizeof(GpuLight));
      for (size_t k = 0; k < n; ++k) {
        const GpuLight l = gpu_light(scene.light_list[lists[static_cast<size_t>(o)][k]], scene.frame_origin);
        std::memcpy(packed.data() + offset + k * sizeof(GpuLight), &l, sizeof l);
      }
      od.light_offset = static_cast<GLintptr>(offset);
      od.light_bytes = static_cast<GLsizeiptr>(n * sizeof(GpuLight));
      stats.lights_per_object[static_cast<size_t>(o)] = static_cast<uint32_t>(n);
      b.objects.push_back(od);
    }
    batches_.push_back(std::move(b));
  }
  glGenBuffers(1, &culled_lights_buffer_);
  glBindBuffer(GL_UNIFORM_BUFFER, culled_lights_buffer_);
  glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(std::max<size_t>(sizeof(GpuLight), packed.size())),
               packed.empty() ? nullptr : packed.data(), GL_STATIC_DRAW);
}

void ProgramVariant::note_draws(const std::vector<int>& visible, int objects, bool can_cull, PrepareStats& stats) const {
  char note[200];
  size_t shaded = 0;
  for (int o : visible) shaded += stats.lights_per_object[static_cast<size_t>(o)];
  std::snprintf(note, sizeof note, "%zu of %d objects drawn, %.3g lights per object (%s), %zu program%s", visible.size(), objects,
                visible.empty() ? 0.0 : static_cast<double>(shaded) / static_cast<double>(visible.size()),
                culled_lights_    ? "culled"
                : !reads_lights() ? "none read"
                : can_cull        ? "none culled"
                                  : "culling off",
                batches_.size(), batches_.size() == 1 ? "" : "s");
  stats.draw_note = note;
}

void ProgramVariant::draw_range(GLint first, GLsizei count) const {
  if (scene_->geometry.path() == DrawPath::Arrays)
    glDrawArrays(GL_TRIANGLES, first, count);
  else
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, reinterpret_cast<const void*>(static_cast<uintptr_t>(first) * 4u));
}

void ProgramVariant::prepare(const SceneGpu& scene, PrepareStats& stats) {
  scene_ = &scene;
  GLint block_bytes = 16384;  // GL 4.5's guaranteed minimum
  glGetIntegerv(GL_MAX_UNIFORM_BLOCK_SIZE, &block_bytes);
  const size_t material_bytes = static_cast<size_t>(scene.geometry.object_count()) * 48;  // MaterialBlock, std140
  if (material_bytes > static_cast<size_t>(block_bytes))
    throw std::runtime_error(std::to_string(scene.geometry.object_count()) + " objects' materials need " + std::to_string(material_bytes) +
                             " bytes of uniform block, more than this GL's " + std::to_string(block_bytes) +
                             " (GL_MAX_UNIFORM_BLOCK_SIZE)");
  cull_ = scene.scene.cull_back_faces;
  // A program that reads no lights gets no light defines: its source, and so its cache key, is the same
  // whatever the lights.
  const bool lights = reads_lights();
  ShaderDefines defines = {{"NUM_LIGHTS", std::to_string(lights ? scene.lights.count() : 0)},
                           {"NUM_OBJECTS", std::to_string(scene.geometry.object_count())}};
  if (lights && scene.lights.any_directional()) defines.push_back({"HAS_DIRECTIONAL_LIGHTS", "1"});
  if (lights && scene.lights.any_ranged()) defines.push_back({"HAS_LIGHT_RANGES", "1"});
  if (scene.geometry.has_albedo()) defines.push_back({"HAS_ALBEDO", "1"});
  // The guards of traps the scene can reach (--guards auto), or all of them: each is work a scene
  // without its trap does not need (docs/benchmarks.md measures them).
  const Scene& s = scene.scene;
  // The margin covers float's error in the GPU's frame (1e-5 of its distance from the scene, and more).
  const Bounds b = scene_bounds(s);
  const double margin = 2.0 * s.min_light_distance +
                        1e-5 * (glm::length(scene.frame_origin - b.center()) + glm::length(s.camera.position - b.center()) + b.radius());
  if (lights && (scene.switches.all_guards || lights_can_reach_surfaces(s, scene.light_list, margin))) {
    defines.push_back({"GUARD_MIN_LIGHT_DISTANCE", "1"});
    stats.guards += "min-light-distance;";
  }
  if (scene.switches.all_guards || scene.geometry.normals_can_vanish()) {
    defines.push_back({"GUARD_VANISHING_NORMALS", "1"});
    stats.guards += "vanishing-normals;";
  }
  if (!stats.guards.empty()) stats.guards.pop_back();
  // --specialize constant folds every light's and material's value into the program; `uniform` (the
  // default) reads them from the blocks, so that its defines carry counts and feature flags only.
  const std::vector<float> exponents = specular_exponents(s, stats);
  if (reads_lights() && scene.choices.specialization == Specialization::Constant) {
    if (!scene.light_list.empty()) defines.push_back({"LIGHTS_CONSTANT", lights_literal(scene.light_list, scene.frame_origin)});
    defines.push_back({"MATERIALS_CONSTANT", materials_literal(s, exponents)});
  } else if (!exponents.empty()) {
    const std::vector<float> block = material_block(s, exponents);
    glGenBuffers(1, &own_materials_);
    glBindBuffer(GL_UNIFORM_BUFFER, own_materials_);
    glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(block.size() * sizeof(float)), block.data(), GL_STATIC_DRAW);
  }
  defines.insert(defines.end(), spec_.defines.begin(), spec_.defines.end());
  add_defines(scene, defines);

  plan_draws(scene, defines, stats);

  const glm::vec3 eye(scene.scene.camera.position - scene.frame_origin);
  GpuFrame frame{};
  std::memcpy(frame.view_projection, glm::value_ptr(scene.view_projection), sizeof frame.view_projection);
  std::memcpy(frame.camera_position, glm::value_ptr(eye), sizeof frame.camera_position);
  frame.min_light_distance = static_cast<float>(s.min_light_distance);
  std::memcpy(frame.global_ambient, glm::value_ptr(s.global_ambient), sizeof frame.global_ambient);
  const glm::vec3 back(glm::normalize(s.camera.position - s.camera.target));
  std::memcpy(frame.view_back, glm::value_ptr(back), sizeof frame.view_back);
  glGenBuffers(1, &frame_block_);
  glBindBuffer(GL_UNIFORM_BUFFER, frame_block_);
  glBufferData(GL_UNIFORM_BUFFER, sizeof frame, &frame, GL_STATIC_DRAW);
  if (scene.geometry.has_albedo()) spec_.attributes |= kUseUv;
  glGenVertexArrays(1, &vao_);
  // A single-object scene compiles the object index away (variants/common/object_vert.glsl).
  scene.geometry.bind_attributes(vao_, scene.geometry.object_count() > 1 ? spec_.attributes : spec_.attributes & ~kUseObject);
  prepare_extra(scene, stats);
}

void ProgramVariant::draw(Pass pass, int /*frame_index*/) {
  glBindVertexArray(vao_);
  glBindBufferBase(GL_UNIFORM_BUFFER, kFrameBinding, frame_block_);
  if (!culled_lights_) scene_->lights.bind();
  scene_->geometry.bind_materials();
  if (own_materials_) glBindBufferBase(GL_UNIFORM_BUFFER, kMaterialsBinding, own_materials_);
  bind_extra();
  glEnable(GL_DEPTH_TEST);
  if (cull_)
    glEnable(GL_CULL_FACE);
  else
    glDisable(GL_CULL_FACE);
  for (const Batch& b : batches_) {
    glUseProgram(pass == Pass::Timed ? b.timed->id() : b.scored->id());
    if (whole_scene_) {
      scene_->geometry.draw();
    } else if (!culled_lights_) {
      const GLsizei n = static_cast<GLsizei>(visible_first_.size());
      if (scene_->geometry.path() == DrawPath::Arrays)
        glMultiDrawArrays(GL_TRIANGLES, visible_first_.data(), visible_count_.data(), n);
      else
        glMultiDrawElements(GL_TRIANGLES, visible_count_.data(), GL_UNSIGNED_INT, visible_offsets_.data(), n);
    } else {
      for (const ObjectDraw& d : b.objects) {
        if (d.light_bytes) glBindBufferRange(GL_UNIFORM_BUFFER, kLightsBinding, culled_lights_buffer_, d.light_offset, d.light_bytes);
        draw_range(d.first, d.count);
      }
    }
  }
}

}  // namespace shadebench
