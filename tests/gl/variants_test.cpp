// Each variant's pixel at a known point equals the lecture's formula worked out by hand.
//
// The scene (tests/support/scenes.cpp): a 2x2 quad at z = 0 facing +z, camera at (0, 0, 5), rendered at
// 65x65 so that pixel (32, 32)'s centre looks exactly at the origin. G = 0.1, Ma = 0.2, Md = 0.6,
// Ms = 0.5, s = 16; one point light with La = 0.3, Ld = 0.9, Ls = 0.6, k = (1, 0.5, 0.25).
//
// Light at (0, 0, 2), at the origin: L = E = H = N = (0, 0, 1), d = 2, att = 1 / (1 + 1 + 1) = 1/3.
//   pixel:    G Ma + att (La Ma + Ld Md N.L) + att Ls Ms (N.H)^s = 0.02 + (0.06 + 0.54) / 3 + 0.3 / 3 = 0.32
//   lightmap: the same without specular = 0.02 + 0.6 / 3 = 0.22
// Per-vertex variants interpolate the colour of the corners; all four are alike by symmetry, so the
// centre shows the corner (1, 1, 0): d = sqrt(6), att = 1 / (2.5 + 0.5 sqrt 6) = 0.2684748,
// N.L = 2 / sqrt 6 = 0.8164966, E = (-1, -1, 5) / sqrt 27, N.H = 0.9023689, (N.H)^16 = 0.1932859:
//   vertex:   0.02 + 0.2684748 (0.06 + 0.54 * 0.8164966 + 0.3 * 0.1932859) = 0.1700470
//   simple:   0.02 + 0.2684748 (0.06 + 0.54 * 0.8164966)                   = 0.1544812
// (Checked with an independent double-precision script; the numbers below are its output.)
//
// Light behind the quad at (0, 1.5, -2), shininess 1: N.L = -0.8 < 0, so no diffuse and no specular:
//   pixel: 0.02 + att * La Ma with d = 2.5, att = 1 / 3.8125: 0.02 + 0.06 / 3.8125 = 0.0357377
//   The lecture's pixel shader, without the N.L > 0 test, would add att Ls Ms N.H = 0.0248835.
#include <gtest/gtest.h>

#include "tests/support/gl.h"

namespace shadebench {
namespace {

constexpr int kSize = 65;
float centre(const ImageRgbaF& img, int channel = 0) { return img.pixels[((32 * kSize) + 32) * 4 + channel]; }

void expect_grey(const ImageRgbaF& img, double expected, double tolerance) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(centre(img, c), expected, tolerance) << "channel " << c;
}

// float32 arithmetic in the shaders: a few ulps of values below 1.
constexpr double kFloatTolerance = 2e-6;

TEST(VariantPixel, FacingLightAtKnownDistance) {
  Scene s = test::quad_scene(16);
  const auto lights = test::quad_lights({0, 0, 2});
  expect_grey(test::render_variant("pixel", s, lights, kSize), 0.32, kFloatTolerance);
}

TEST(VariantVertex, InterpolatesTheCornersExactValue) {
  Scene s = test::quad_scene(16);
  const auto lights = test::quad_lights({0, 0, 2});
  expect_grey(test::render_variant("vertex", s, lights, kSize), 0.170046976458311, kFloatTolerance);
}

TEST(VariantSimple, HasNoSpecular) {
  Scene s = test::quad_scene(16);
  const auto lights = test::quad_lights({0, 0, 2});
  expect_grey(test::render_variant("simple", s, lights, kSize), 0.15448119830924947, kFloatTolerance);
}

TEST(VariantLightmap, BakedAmbientAndDiffuse) {
  Scene s = test::quad_scene(16);
  const auto lights = test::quad_lights({0, 0, 2});
  // The map is stored as RGBA16F (11-bit mantissa: relative error up to 2^-11 = 4.9e-4 of 0.22, i.e.
  // 1.1e-4) and the centre is interpolated between texel centres 1/255 apart (a change below 1e-5).
  expect_grey(test::render_variant("lightmap", s, lights, kSize), 0.22, 1.5e-4);
}

// Lights add up: N copies of the light above, each with a 1/N share of La, Ld and Ls, give the one
// light's values (the formula is linear in the colours). 8 and 12 copies, each through the uniform
// block (the default) and folded as constants (--specialize constant): every path renders the
// hand-worked pixels above, to float rounding over the sum.
TEST(VariantLightPaths, CopiesOfALightGiveItsValueThroughBothPaths) {
  Scene s = test::quad_scene(16);
  const struct {
    const char* variant;
    double expected, tolerance;
  } cases[] = {
      {"pixel", 0.32, 4e-6}, {"vertex", 0.170046976458311, 4e-6}, {"simple", 0.15448119830924947, 4e-6}, {"lightmap", 0.22, 1.5e-4}};
  for (int n : {8, 12}) {
    Light one = test::quad_lights({0, 0, 2})[0];
    one.ambient /= static_cast<float>(n), one.diffuse /= static_cast<float>(n), one.specular /= static_cast<float>(n);
    const std::vector<Light> lights(static_cast<size_t>(n), one);
    for (const auto& c : cases)
      for (Specialization path : {Specialization::Uniform, Specialization::Constant}) {
        SCOPED_TRACE(std::string(c.variant) + ", " + std::to_string(n) + " lights, " + to_string(path));
        expect_grey(test::render_variant(c.variant, s, lights, kSize, path), c.expected, c.tolerance);
      }
  }
}

TEST(VariantPixel, NoSpecularWhereTheLightIsBehind) {
  Scene s = test::quad_scene(1);
  const auto lights = test::quad_lights({0, 1.5f, -2});
  expect_grey(test::render_variant("pixel", s, lights, kSize), 0.0357377049180328, kFloatTolerance);
}

TEST(VariantVertex, NoSpecularWhereTheLightIsBehind) {
  Scene s = test::quad_scene(1);
  const auto lights = test::quad_lights({0, 1.5f, -2});
  // Corners (1, 1, 0) and (-1, -1, 0) (or the other diagonal: the same by symmetry), ambient only:
  // 0.02 + 0.06 (att(sqrt 5.25) + att(sqrt 11.25)) / 2 = 0.0341401.
  expect_grey(test::render_variant("vertex", s, lights, kSize), 0.03414010176670962, kFloatTolerance);
}

TEST(VariantPixel, ShininessZeroMeansPowerOne) {
  // s = 0: (N.H)^0 = 1 wherever N.L > 0 (docs/design.md, Conventions); at the origin N.H = 1 anyway, so use a
  // light off-axis at (1, 0, 2): d = sqrt 5, att = 1 / (1 + 0.5 sqrt 5 + 1.25) = 0.2969093, N.L = 2 / sqrt 5;
  // C = 0.02 + att (0.06 + 0.54 * 0.8944272 + 0.3 * 1) = 0.2702916 (independent script).
  Scene s = test::quad_scene(0);
  const auto lights = test::quad_lights({1, 0, 2});
  expect_grey(test::render_variant("pixel", s, lights, kSize), 0.2702916199645733, kFloatTolerance);
}

TEST(Variants, EveryPixelIsFiniteAndBackgroundStaysBlack) {
  Scene s = test::quad_scene(16);
  const auto lights = test::quad_lights({0, 0, 2});
  for (const char* v : {"simple", "vertex", "pixel", "lightmap"}) {
    ImageRgbaF img = test::render_variant(v, s, lights, kSize);
    for (float x : img.pixels) ASSERT_TRUE(std::isfinite(x)) << v;
    EXPECT_EQ(img.pixels[0], 0.0f) << v;  // the corner pixel sees no quad
  }
}

}  // namespace
}  // namespace shadebench
