#pragma once
// The fixed `calibration` workload measured in every round of every run (design.md, Timing): a flat
// full-screen pass and a fixed mesh, independent of the variants, so that `compare` can divide out the
// machine's own drift between two runs.
#include <memory>

#include "harness/gl/render_target.h"
#include "harness/gl/shader_program.h"

namespace shadebench {

class Calibration {
 public:
  Calibration();  // throws std::runtime_error
  ~Calibration();
  Calibration(const Calibration&) = delete;
  Calibration& operator=(const Calibration&) = delete;
  void draw() const;
  size_t triangles() const { return static_cast<size_t>(vertex_count_ / 3) + 1; }  // mesh + full-screen
  double compile_ms() const { return compile_ms_; }
  double upload_ms() const { return upload_ms_; }

 private:
  ShaderProgram flat_, mesh_;
  GLuint vao_ = 0, empty_vao_ = 0, buffer_ = 0;
  GLsizei vertex_count_ = 0;
  double compile_ms_ = 0.0, upload_ms_ = 0.0;
};

}  // namespace shadebench
