#pragma once
// Shared machinery for variants that are one program drawing the scene's geometry: builds the timed and
// scored programs from the variant's files (through the run's program cache), fills the case's frame
// block (camera, G, d_min) and draws. A variant that needs more (textures, a bake) overrides
// prepare_extra and bind_extra.
#include <memory>
#include <string>
#include <vector>

#include "harness/gl/shader_program.h"
#include "variants/variant.h"

namespace shadebench {

// Empty when a program that passes `per_light` varying slots per light and `fixed` others fits this GL's
// GL_MAX_VARYING_VECTORS under `lights` lights; else the one line that says it does not.
std::string varying_budget_reason(size_t lights, double per_light, size_t fixed);

class ProgramVariant : public Variant {
 public:
  explicit ProgramVariant(ProgramSpec spec) : spec_(std::move(spec)) {}
  ~ProgramVariant() override;
  std::string unsupported_reason(const Scene&, size_t lights) const override;
  void prepare(const SceneGpu& scene, PrepareStats& stats) override;
  void draw(Pass pass, int frame_index) override;

 protected:
  // Extra defines (the common ones: NUM_LIGHTS, NUM_OBJECTS, HAS_DIRECTIONAL_LIGHTS, HAS_ALBEDO, the
  // guards, and under `constant` the folded values).
  virtual void add_defines(const SceneGpu&, ShaderDefines&) const {}
  virtual void prepare_extra(const SceneGpu&, PrepareStats&) {}
  virtual void bind_extra() const {}
  // Each object's specular exponent where the variant replaces the scene's s (empty: it does not); the
  // program then reads its own material block (the matched Phong variants).
  virtual std::vector<float> specular_exponents(const Scene&, PrepareStats&) const { return {}; }
  // False for a variant whose program reads no lights (its specialisation is n/a: nothing is folded).
  virtual bool reads_lights() const { return true; }
  GLuint vao() const { return vao_; }  // the case's vertex array (prepare_extra may add attributes)

 private:
  // The objects one program draws: under light culling, those reached by the same number of lights,
  // each with its own range of the culled light buffer.
  struct ObjectDraw {
    GLintptr light_offset = 0;
    GLsizeiptr light_bytes = 0;
    GLint first = 0;
    GLsizei count = 0;
  };
  struct Batch {
    std::shared_ptr<const ShaderProgram> timed, scored;
    std::vector<ObjectDraw> objects;
  };
  void plan_draws(const SceneGpu& scene, const ShaderDefines& defines, PrepareStats& stats);
  Batch build_batch(const SceneGpu& scene, const ShaderDefines& defines, PrepareStats& stats) const;
  void plan_one_batch(const SceneGpu& scene, const std::vector<int>& visible, const ShaderDefines& defines, PrepareStats& stats);
  void plan_culled_batches(const SceneGpu& scene, const std::vector<int>& visible, const std::vector<std::vector<uint32_t>>& lists,
                           const ShaderDefines& defines, PrepareStats& stats);
  void note_draws(const std::vector<int>& visible, int objects, bool can_cull, PrepareStats& stats) const;
  void draw_range(GLint first, GLsizei count) const;

  ProgramSpec spec_;
  std::vector<Batch> batches_;
  bool whole_scene_ = true;     // one draw of everything (nothing culled)
  bool culled_lights_ = false;  // per-object light ranges from culled_lights_buffer_
  // Frustum culling without light culling: one multi-draw of the visible objects.
  std::vector<GLint> visible_first_;
  std::vector<GLsizei> visible_count_;
  std::vector<const void*> visible_offsets_;
  GLuint vao_ = 0, frame_block_ = 0, culled_lights_buffer_ = 0, own_materials_ = 0;
  const SceneGpu* scene_ = nullptr;
  bool cull_ = true;
};

}  // namespace shadebench
