#pragma once
// The texture calibration (`calibration-texture`): a frozen copy of what a lightmapped case of about
// 1,000 triangles draws, independent of the lightmap variant's code: the spheres layout (9 spheres of
// 5 rings on a 12x12-quad ground, 1,008 triangles, indexed) from a fixed camera, each fragment one
// bilinear lookup in a 256x256x10 RGBA16F array at its object's chart coordinate and layer.
//
// Why: the lightmapped cases of 1e3 and 1e4 triangles drift between runs by 8-30% at one state of the
// light calibration, together, and no other case does (96 ci runs: run-level standard deviation of
// their calibrated log median 0.051-0.067 against 0.008-0.031). The drift follows the texture lookup
// in any format (rgba16f, r11f_g11f_b10f, rgba8, rgba32f, rgb9_e5 interleaved: correlation 0.4-0.8),
// but a full-screen lookup without geometry did not follow it; so this workload keeps the lightmap
// case's whole structure (README, compare).
#include <glad/gl.h>

#include "harness/gl/shader_program.h"

namespace shadebench {

class TextureWorkload {
 public:
  TextureWorkload();  // throws std::runtime_error
  ~TextureWorkload();
  TextureWorkload(const TextureWorkload&) = delete;
  TextureWorkload& operator=(const TextureWorkload&) = delete;
  void draw() const;
  size_t triangles() const { return static_cast<size_t>(index_count_ / 3); }
  size_t texture_bytes() const;
  double compile_ms() const { return compile_ms_; }
  double upload_ms() const { return upload_ms_; }

 private:
  ShaderProgram program_;
  GLuint vao_ = 0, buffer_ = 0, indices_ = 0, texture_ = 0;
  GLsizei index_count_ = 0;
  double compile_ms_ = 0.0, upload_ms_ = 0.0;
};

}  // namespace shadebench
