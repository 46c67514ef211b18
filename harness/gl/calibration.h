#pragma once
// The calibration workload: a flat full-screen pass and a sphere of 20,448 triangles drawn unindexed,
// measured in every round of every run. Its geometry is built here from constants, by no code that a
// scene or a variant uses, so that no change to them moves it. `compare` reads it as a diagnostic:
// between runs of different times, a calibration that moved past a tolerance means the machine did,
// and the verdict is inconclusive (docs/ci.md).
#include <cstdint>
#include <vector>

#include "harness/gl/shader_program.h"

namespace shadebench {

class Calibration {
 public:
  // Bumped whenever what it draws changes; compare refuses to read runs of other versions together.
  static constexpr int kVersion = 2;
  static constexpr int kRings = 72;  // 4 R (R - 1) = 20,448 triangles

  Calibration();  // throws std::runtime_error
  ~Calibration();
  Calibration(const Calibration&) = delete;
  Calibration& operator=(const Calibration&) = delete;
  void draw() const;
  size_t triangles() const { return vertex_count_ / 3 + 1; }  // the sphere and the full-screen triangle

  // The sphere's vertices as uploaded: every triangle's corners, x y z then nx ny nz, in the space of
  // calibration_mesh.vert.
  static std::vector<float> sphere_vertices();

 private:
  ShaderProgram flat_, mesh_;
  GLuint vao_ = 0, empty_vao_ = 0, buffer_ = 0;
  size_t vertex_count_ = 0;
};

}  // namespace shadebench
