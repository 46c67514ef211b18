// The lecture's approximations (docs/design.md, Approximations): each one's pixel, worked out by hand,
// where it differs from its exact sibling, and where it must agree.
//
// The scene of tests/gl/variants_test.cpp: a 2x2 quad at z = 0 facing +z, camera at (0, 0, 5), 65x65
// (pixel (32, 32) looks at the origin); G = 0.1, Ma = 0.2, Md = 0.6, Ms = 0.5; one point light with
// La = 0.3, Ld = 0.9, Ls = 0.6, k = (1, 0.5, 0.25). Below, A = G Ma + att (La Ma + Ld Md max(N.L, 0))
// and S = att Ls Ms, so that a pixel is A + S f with f the specular factor. (The numbers were checked
// with an independent double-precision script of these formulas.)
#include <gtest/gtest.h>

#include <cmath>

#include "harness/core/phong_match.h"
#include "tests/support/gl.h"

namespace shadebench {
namespace {

constexpr int kSize = 65;
float at(const ImageRgbaF& img, int i, int j) { return img.pixels[((static_cast<size_t>(j) * kSize) + i) * 4]; }
constexpr double kFloat = 3e-6;  // float32 arithmetic on values below 1

// Phong at the same exponent. Light at (1, 0, 2), s = 16, at the origin: d = sqrt 5, att = 1 / (2.25 +
// 0.5 sqrt 5) = 0.2969090, N.L = 2 / sqrt 5, A = 0.02 + att (0.06 + 0.54 * 0.8944272) = 0.1812189.
// Phong: R = reflect(-L, N) = (-1, 0, 2) / sqrt 5, R.E = 2 / sqrt 5, f = 0.8^8 = 0.16777216:
// 0.1961628. Blinn-Phong: H = normalize(L + E), N.H = 0.9732490, f = 0.6480029: 0.2389391. With the
// light on the axis (0, 0, 2), R = H = N = E: both give the exact 0.32.
TEST(Approximations, PhongAtTheSameExponentDimsAnOffAxisHighlight) {
  const Scene s = test::quad_scene(16);
  EXPECT_NEAR(at(test::render_variant("pixel-phong", s, test::quad_lights({1, 0, 2}), kSize), 32, 32), 0.19616280985340548, kFloat);
  EXPECT_NEAR(at(test::render_variant("pixel", s, test::quad_lights({1, 0, 2}), kSize), 32, 32), 0.2389391305387531, kFloat);
  EXPECT_NEAR(at(test::render_variant("pixel-phong", s, test::quad_lights({0, 0, 2}), kSize), 32, 32), 0.32, kFloat);
}

// vertex-phong: the centre shows the corner (1, 1, 0) (all four alike), light at (0, 0, 2):
// L = (-1, -1, 2) / sqrt 6, R = (1, 1, 2) / sqrt 6, E = (-1, -1, 5) / sqrt 27, R.E = 8 / sqrt 162 =
// 0.6285394, f = R.E^16 = 5.9227e-4 against Blinn-Phong's 0.1932859: 0.1545290 against vertex's
// 0.1700470. At s = 0 both factors are 1 (pow(x, 0) = 1): both 0.2350236.
TEST(Approximations, VertexPhongAtTheCorners) {
  const auto lights = test::quad_lights({0, 0, 2});
  EXPECT_NEAR(at(test::render_variant("vertex-phong", test::quad_scene(16), lights, kSize), 32, 32), 0.15452898912013233, kFloat);
  EXPECT_NEAR(at(test::render_variant("vertex-phong", test::quad_scene(0), lights, kSize), 32, 32), 0.23502362748451755, kFloat);
  EXPECT_NEAR(at(test::render_variant("vertex", test::quad_scene(0), lights, kSize), 32, 32), 0.23502362748451755, kFloat);
}

// The infinite viewer: E = (0, 0, 1) everywhere. Pixel (40, 32) looks at x = 5 tan(22.5 deg) 16/65 =
// 0.5098013 on the quad; light at (0, 0, 2), s = 16: exact E = (-x, 0, 5) / |.| gives 0.2839328, the
// constant E 0.2938309. At the centre the view axis is the exact E: both 0.32.
TEST(Approximations, TheInfiniteViewerDiffersOffAxisAndAgreesOnIt) {
  const Scene s = test::quad_scene(16);
  const auto lights = test::quad_lights({0, 0, 2});
  const ImageRgbaF approx = test::render_variant("pixel-infinite-viewer", s, lights, kSize);
  const ImageRgbaF exact = test::render_variant("pixel", s, lights, kSize);
  EXPECT_NEAR(at(approx, 40, 32), 0.29383090884000335, kFloat);
  EXPECT_NEAR(at(exact, 40, 32), 0.2839328154781764, kFloat);
  EXPECT_NEAR(at(approx, 32, 32), 0.32, kFloat);
}

// Ungated specular: light behind the quad at (0, 1.5, -2), s = 1: N.L = -0.8, d = 2.5, att = 1 / 3.8125;
// exact: A alone = 0.02 + 0.06 / 3.8125 = 0.0357377; the lecture's pixel shader adds S N.H with
// H = normalize((0, 0.6, -0.8) + (0, 0, 1)), N.H = 1 / sqrt 10: + 0.0248835 = 0.0606212. With the
// light in front both give 0.32.
TEST(Approximations, UngatedSpecularLightsTheFaceTurnedAway) {
  const Scene s = test::quad_scene(1);
  EXPECT_NEAR(at(test::render_variant("pixel-ungated-specular", s, test::quad_lights({0, 1.5f, -2}), kSize), 32, 32), 0.060621201260341345,
              kFloat);
  EXPECT_NEAR(at(test::render_variant("pixel", s, test::quad_lights({0, 1.5f, -2}), kSize), 32, 32), 0.0357377049180328, kFloat);
  EXPECT_NEAR(at(test::render_variant("pixel-ungated-specular", test::quad_scene(16), test::quad_lights({0, 0, 2}), kSize), 32, 32), 0.32,
              kFloat);
}

// No renormalisation: corner normals tilted outwards, normalize((+-0.5, +-0.5, 1)); at the centre (the
// middle of the diagonal from corner 0 to corner 2) the interpolated normal is (0, 0, sqrt(2/3)).
// Light at (0, 0, 2), s = 16: N.L = N.H = 0.8164966, f = (2/3)^8: 0.02 + (0.06 + 0.54 * 0.8164966) / 3 +
// 0.1 * 0.0390184 = 0.1908712; renormalised, the exact 0.32. With flat normals both give 0.32.
TEST(Approximations, AnUnnormalisedNormalIsShort) {
  Scene s = test::quad_scene(16);
  const float a = 0.5f;
  s.objects[0].mesh.normals = {glm::normalize(glm::vec3(-a, -a, 1)), glm::normalize(glm::vec3(a, -a, 1)),
                               glm::normalize(glm::vec3(a, a, 1)), glm::normalize(glm::vec3(-a, a, 1))};
  const auto lights = test::quad_lights({0, 0, 2});
  EXPECT_NEAR(at(test::render_variant("pixel-no-renormalize", s, lights, kSize), 32, 32), 0.19087122879805304, kFloat);
  EXPECT_NEAR(at(test::render_variant("pixel", s, lights, kSize), 32, 32), 0.32, kFloat);
  EXPECT_NEAR(at(test::render_variant("pixel-no-renormalize", test::quad_scene(16), lights, kSize), 32, 32), 0.32, kFloat);
}

// Flat: every corner normal tilted to normalize(0.5, 0, 1); the pixel variant shades with it (N.L =
// N.H = 2 / sqrt 5 under the light at (0, 0, 2): 0.02 + (0.06 + 0.54 * 0.8944272) / 3 + 0.1 * 0.8^8 =
// 0.2177741), flat with the face's own (0, 0, 1): 0.32. On the flat quad they agree.
TEST(Approximations, FlatShadesWithTheFacesNormal) {
  Scene s = test::quad_scene(16);
  s.objects[0].mesh.normals.assign(4, glm::normalize(glm::vec3(0.5f, 0.0f, 1.0f)));
  const auto lights = test::quad_lights({0, 0, 2});
  EXPECT_NEAR(at(test::render_variant("flat", s, lights, kSize), 32, 32), 0.32, kFloat);
  EXPECT_NEAR(at(test::render_variant("pixel", s, lights, kSize), 32, 32), 0.21777411037998484, kFloat);
  EXPECT_NEAR(at(test::render_variant("flat", test::quad_scene(16), lights, kSize), 32, 32), 0.32, kFloat);
}

// The matched exponent: the off-axis light of the first test, s = 16, Phong at the searched p (a quarter
// of s by the rule of thumb): A + S (2 / sqrt 5)^p with A = 0.1812189 and S = att Ls Ms = 0.0890727.
TEST(Approximations, MatchedPhongUsesTheSearchedExponent) {
  const double p = match_phong_exponent(16.0).exponent;
  ASSERT_GT(p, 16.0 / 5.0);
  ASSERT_LT(p, 16.0 / 3.0);
  const double expected = 0.18121888465308958 + 0.08907273531148367 * std::pow(2.0 / std::sqrt(5.0), p);
  const Scene s = test::quad_scene(16);
  EXPECT_NEAR(at(test::render_variant("pixel-phong-matched", s, test::quad_lights({1, 0, 2}), kSize), 32, 32), expected, kFloat);
  EXPECT_NEAR(at(test::render_variant("pixel-phong-matched", s, test::quad_lights({1, 0, 2}), kSize, Specialization::Constant), 32, 32),
              expected, kFloat);
  // vertex-phong-matched at the corners of the second test: A + S R.E^p with R.E = 8 / sqrt 162,
  // d = sqrt 6, att = 1 / (2.5 + 0.5 sqrt 6), A = 0.02 + att (0.06 + 0.54 * 2 / sqrt 6) = 0.1544812 and
  // S = 0.3 att = 0.0805424.
  EXPECT_NEAR(at(test::render_variant("vertex-phong-matched", s, test::quad_lights({0, 0, 2}), kSize), 32, 32),
              0.15448119830924942 + 0.08054242917526806 * std::pow(8.0 / std::sqrt(162.0), p), kFloat);
  // s = 0 matches p = 0: both factors are 1, and vertex-phong-matched gives vertex's value.
  EXPECT_NEAR(at(test::render_variant("vertex-phong-matched", test::quad_scene(0), test::quad_lights({0, 0, 2}), kSize), 32, 32),
              0.23502362748451755, kFloat);
}

// Interpolated distance: light at (0, 0, 0.5) over the centre, s = 16 (N.L = N.H = 1): a pixel is
// 0.02 + 0.9 att. Exact d = 0.5, att = 1 / 1.3125: 0.7057143; every corner is 1.5 away, so the
// interpolated d is 1.5 and att = 1 / 2.3125: 0.4091892. Without distance attenuation (k = (1, 0, 0))
// both give 0.92.
TEST(Approximations, InterpolatedDistanceMissesALightCloseToALargeTriangle) {
  const Scene s = test::quad_scene(16);
  EXPECT_NEAR(at(test::render_variant("pixel-interpolated-distance", s, test::quad_lights({0, 0, 0.5f}), kSize), 32, 32),
              0.40918918918918923, kFloat);
  EXPECT_NEAR(at(test::render_variant("pixel", s, test::quad_lights({0, 0, 0.5f}), kSize), 32, 32), 0.7057142857142857, kFloat);
  auto unattenuated = test::quad_lights({0, 0, 0.5f});
  unattenuated[0].attenuation = glm::vec3(1, 0, 0);
  EXPECT_NEAR(at(test::render_variant("pixel-interpolated-distance", s, unattenuated, kSize), 32, 32), 0.92, kFloat);
}

// The lecture's shader pair, light at (1, 0, 2), s = 16, at the centre (halfway between corners
// (-1, -1) and (1, 1)): its lightDir interpolates (2, 1, 2) / 3 and (0, -1, 2) / sqrt 5, renormalised
// N.L = 0.9175879 (exact: 0.8944272); its dist, the length of the interpolated (1, 0, 2), is the exact
// sqrt 5; its half vector normalize(normalize((1, 0, -3)) + (0, 0, 1)) has N.H = 0.1601822, so no
// visible specular: 0.02 + att (0.54 N.L + 0.06) = 0.1849323 (pixel: 0.2389391). A light behind the
// camera on its axis, (0, 0, 8), makes every term exact at the centre: both 0.02 + 0.9 / 21.
TEST(Approximations, TheLecturesShaderPair) {
  const Scene s = test::quad_scene(16);
  EXPECT_NEAR(at(test::render_variant("lecture", s, test::quad_lights({1, 0, 2}), kSize), 32, 32), 0.18493227004988197, kFloat);
  EXPECT_NEAR(at(test::render_variant("lecture", s, test::quad_lights({0, 0, 8}), kSize), 32, 32), 0.06285714285714286, kFloat);
  EXPECT_NEAR(at(test::render_variant("pixel", s, test::quad_lights({0, 0, 8}), kSize), 32, 32), 0.06285714285714286, kFloat);
  EXPECT_NEAR(at(test::render_variant("lecture", s, test::quad_lights({1, 0, 2}), kSize, Specialization::Constant), 32, 32),
              0.18493227004988197, kFloat);
}

}  // namespace
}  // namespace shadebench
