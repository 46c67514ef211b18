#pragma once
// Shared machinery for variants that are one program drawing the scene's geometry: builds the timed and
// scored programs from the variant's files (through the run's program cache), fills the case's frame
// block (camera, G, d_min) and draws. A variant that needs more (textures, a bake) overrides
// prepare_extra and bind_extra.
#include <memory>
#include <string>

#include "harness/gl/shader_program.h"
#include "variants/variant.h"

namespace shadebench {

class ProgramVariant : public Variant {
 public:
  ProgramVariant(std::string vert, std::string frag, unsigned attributes)
      : vert_(std::move(vert)), frag_(std::move(frag)), attributes_(attributes) {}
  ~ProgramVariant() override;
  void prepare(const SceneGpu& scene, PrepareStats& stats) override;
  void draw(Pass pass, int frame_index) override;

 protected:
  // Extra defines (the common ones: NUM_LIGHTS, NUM_OBJECTS, HAS_DIRECTIONAL_LIGHTS, HAS_ALBEDO, the
  // guards, and under `constant` the folded values).
  virtual void add_defines(const SceneGpu&, ShaderDefines&) const {}
  virtual void prepare_extra(const SceneGpu&, PrepareStats&) {}
  virtual void bind_extra() const {}
  // False for a variant whose program reads no lights (its specialisation is n/a: nothing is folded).
  virtual bool reads_lights() const { return true; }

 private:
  std::string vert_, frag_;
  unsigned attributes_;
  std::shared_ptr<const ShaderProgram> timed_, scored_;
  GLuint vao_ = 0, frame_block_ = 0;
  const SceneGpu* scene_ = nullptr;
  bool cull_ = true;
};

}  // namespace shadebench
