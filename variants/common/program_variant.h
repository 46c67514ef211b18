#pragma once
// Shared machinery for variants that are one program drawing the scene's geometry: compiles the timed
// and scored programs from the variant's files, sets the camera and ambient uniforms once, and draws.
// A variant that needs more (textures, a bake) overrides prepare_extra and bind_extra.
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
  // Extra defines (the common ones: NUM_LIGHTS, NUM_OBJECTS, HAS_DIRECTIONAL_LIGHTS).
  virtual void add_defines(const SceneGpu&, ShaderDefines&) const {}
  virtual void prepare_extra(const SceneGpu&, PrepareStats&) {}
  virtual void bind_extra() const {}
  virtual void set_uniforms(const ShaderProgram&) const {}

 private:
  std::string vert_, frag_;
  unsigned attributes_;
  ShaderProgram timed_, scored_;
  GLuint vao_ = 0;
  const SceneGpu* scene_ = nullptr;
  bool cull_ = true;
};

}  // namespace shadebench
