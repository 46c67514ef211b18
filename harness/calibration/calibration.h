#pragma once
// The fixed calibration workloads measured in every round of every run (design.md, Timing), independent
// of the variants, so that `compare` can divide out the machine's own drift between two runs:
// - `calibration`: a flat full-screen pass and a 20,448-triangle sphere drawn unindexed, as a short
//   burst before every case (compare also reads the machine's speed state off it);
// - `calibration-dense`: a 99,224-triangle indexed sphere, once per round. compare divides a case by
//   the two interpolated in log triangles (machine_state.h, calibration_weight);
// - `calibration-texture`: a lightmap-like textured draw (texture_workload.h), as a burst before every
//   case with a texture of its own (texture_bytes > 0), whose light calibration it replaces in the ladder.
// Why two: over 56 pinned ci runs, the 1e5-triangle cases drifted between runs apart from the light
// calibration, and together (standard deviation of their calibrated log median 0.044-0.059; divided by
// one of them instead, 0.014-0.043). Over 40 later runs without that drift the dense calibration
// explained them as well as one of them did (README, compare).
#include <memory>

#include "harness/calibration/texture_workload.h"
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
  void draw_dense() const;
  const TextureWorkload& texture() const { return texture_; }
  size_t triangles() const { return static_cast<size_t>(vertex_count_ / 3) + 1; }  // mesh + full-screen
  size_t dense_triangles() const { return static_cast<size_t>(dense_index_count_ / 3); }
  double compile_ms() const { return compile_ms_; }
  double upload_ms() const { return upload_ms_; }
  double dense_upload_ms() const { return dense_upload_ms_; }

 private:
  ShaderProgram flat_, mesh_;
  TextureWorkload texture_;
  GLuint vao_ = 0, empty_vao_ = 0, buffer_ = 0;
  GLuint dense_vao_ = 0, dense_buffer_ = 0, dense_indices_ = 0;
  GLsizei vertex_count_ = 0, dense_index_count_ = 0;
  double compile_ms_ = 0.0, upload_ms_ = 0.0, dense_upload_ms_ = 0.0;
};

}  // namespace shadebench
