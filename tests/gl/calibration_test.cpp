// The calibration workload is frozen: its geometry comes from its own constants, and any change to it
// must be deliberate (a new Calibration::kVersion, which compare refuses to mix with the old one).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "harness/gl/calibration.h"
#include "harness/gl/gl_info.h"
#include "harness/gl/shader_program.h"
#include "tests/support/gl.h"

namespace shadebench {
namespace {

uint64_t fnv1a(const void* data, size_t n, uint64_t h = 0xcbf29ce484222325ull) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}
uint64_t fnv1a(const std::vector<float>& v) { return fnv1a(v.data(), v.size() * sizeof(float)); }

TEST(Calibration, ItsSphereIsTheSphereOfItsConstants) {
  const std::vector<float> v = Calibration::sphere_vertices();
  const size_t triangles = 4 * Calibration::kRings * (Calibration::kRings - 1);  // 2 caps of 2R + 2 (R - 2) bands of 2R
  ASSERT_EQ(triangles, 20448u);
  ASSERT_EQ(v.size(), triangles * 3 * 6);
  for (size_t i = 0; i < v.size(); i += 6) {
    const float r = std::sqrt(v[i] * v[i] + v[i + 1] * v[i + 1] + v[i + 2] * v[i + 2]);
    ASSERT_NEAR(r, 0.8f, 1e-6f);                                                    // on the sphere of radius 0.8
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(v[i + 3 + k], v[i + k] / 0.8f, 1e-6f);  // the exact normal
  }
}

TEST(Calibration, ItsVerticesAndShadersAreFrozen) {
  // The hashes of version 2's vertex data and shaders. If this fails, what the calibration draws
  // changed: if that is meant, bump Calibration::kVersion and record the new hashes here.
  EXPECT_EQ(Calibration::kVersion, 2);
  EXPECT_EQ(fnv1a(Calibration::sphere_vertices()), 0x8d4abf462ebfd834ull) << std::hex << fnv1a(Calibration::sphere_vertices());
  uint64_t h = 0xcbf29ce484222325ull;
  for (const char* f : {"harness/gl/calibration_fullscreen.vert", "harness/gl/calibration_flat.frag", "harness/gl/calibration_mesh.vert",
                        "harness/gl/calibration_mesh.frag"}) {
    const std::string source = load_shader_source(f);
    h = fnv1a(source.data(), source.size(), h);
  }
  EXPECT_EQ(h, 0xa4d5ee3e23d216e3ull) << std::hex << h;
}

TEST(Calibration, DrawsWithoutAGlError) {
  test::egl();
  Calibration c;
  EXPECT_EQ(c.triangles(), 20449u);  // and the full-screen triangle
  RenderTarget target(64, 36, ColorFormat::Rgba8, false);
  const float black[4] = {0, 0, 0, 1};
  target.bind();
  target.clear(black);
  c.draw();
  glFinish();
  EXPECT_EQ(gl_errors(), "");
}

}  // namespace
}  // namespace shadebench
