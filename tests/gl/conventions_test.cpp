// The trap rules of docs/design.md, Conventions, each at a pixel whose value is worked out by hand, in
// the GLSL (through the real pipeline) and in the reference alike. Without its rule each pixel would
// be NaN or Inf.
//
// The scene: tests/support/scenes.cpp's 2x2 quad at z = 0 facing +z, camera at (0, 0, 5), rendered at
// 65x65 so that pixel (32, 32)'s centre looks exactly at the origin, where P = (0, 0, 0), E = (0, 0, 1).
// Here G = 0, Ma = 0 and La = 0, so that only the term under test remains.
#include <gtest/gtest.h>

#include <cmath>

#include "harness/core/reference/reference_renderer.h"
#include "tests/support/gl.h"
#include "variants/scored_frame.h"

namespace shadebench {
namespace {

constexpr int kSize = 65;
float centre(const ImageRgbaF& img, int channel = 0) { return img.pixels[((32 * kSize) + 32) * 4 + channel]; }

Scene bare_quad(float shininess, float specular) {
  Scene s = test::quad_scene(shininess);
  s.global_ambient = glm::vec3(0.0f);
  s.objects[0].material.ambient = glm::vec3(0.0f);
  s.objects[0].material.diffuse = glm::vec3(0.5f);
  s.objects[0].material.specular = glm::vec3(specular);
  s.objects[0].surface = NoAnalyticSurface{};  // the reference casts the mesh, with its normals
  return s;
}

Light directional(glm::dvec3 towards) {
  Light l;
  l.type = Light::Type::Directional;
  l.position = glm::normalize(towards);
  l.ambient = glm::vec3(0.0f);
  l.diffuse = l.specular = glm::vec3(1.0f);
  return l;
}

float reference_centre(const Scene& s, const std::vector<Light>& lights) {
  return render_reference(s, lights, kSize, kSize, 1).color.pixels[((32 * kSize) + 32) * 4];
}

// A light on the surface with k0 = 0, k1 = 1: d = 0 < d_min, so att = 1 / (k1 d_min) and L = N.
// With d_min = 1e-5 sqrt 2 (the quad's bounding radius is sqrt 2): Ld Md att = 0.5 / 1.4142136e-5 = 35355.339.
TEST(Conventions, ALightOnTheSurfaceStaysFinite) {
  Scene s = bare_quad(0.0f, 0.0f);
  s.min_light_distance = 1e-5 * std::sqrt(2.0);
  Light l;
  l.position = glm::dvec3(0.0);
  l.attenuation = glm::vec3(0.0f, 1.0f, 0.0f);
  l.ambient = glm::vec3(0.0f);
  l.diffuse = glm::vec3(1.0f);
  l.specular = glm::vec3(0.0f);
  const ImageRgbaF gpu = test::render_variant("pixel", s, {l}, kSize);
  EXPECT_NEAR(centre(gpu), 35355.339, 35355.339 * 1e-5);
  EXPECT_NEAR(reference_centre(s, {l}), 35355.339, 35355.339 * 1e-6);
}

// L exactly opposite E: a directional light from behind, (0, 0, -1), and normals tilted to
// (0, 0.8, -0.6) so that N.L = 0.6 > 0. L + E = 0 has no half vector: no specular, only Ld Md N.L = 0.3
// (with shininess 0, any half vector would add Ms = 1).
TEST(Conventions, NoSpecularWhereLPlusEIsZero) {
  Scene s = bare_quad(0.0f, 1.0f);
  s.objects[0].mesh.normals.assign(4, glm::vec3(0.0f, 0.8f, -0.6f));
  const std::vector<Light> lights = {directional({0, 0, -1})};
  const ImageRgbaF gpu = test::render_variant("pixel", s, lights, kSize);
  EXPECT_NEAR(centre(gpu), 0.3, 1e-6);
  EXPECT_NEAR(reference_centre(s, lights), 0.3, 2e-7);  // stored as float
}

// Normals (-1, 0, 0) on the left corners and (1, 0, 0) on the right interpolate to zero length down the
// middle: the face normal (0, 0, 1), towards the eye, stands in. Light along +z: Ld Md N.L = 0.5.
TEST(Conventions, TheFaceNormalStandsInForAVanishedNormal) {
  Scene s = bare_quad(0.0f, 0.0f);
  s.objects[0].mesh.normals = {{-1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {-1, 0, 0}};
  const std::vector<Light> lights = {directional({0, 0, 1})};
  const ImageRgbaF gpu = test::render_variant("pixel", s, lights, kSize);
  EXPECT_NEAR(centre(gpu), 0.5, 1e-6);
  EXPECT_NEAR(reference_centre(s, lights), 0.5, 2e-7);  // stored as float
}

// The pow base below zero. Normals tilted to N = (0, 0.8, -0.6) (an interpolated normal may face away
// from the eye), light along L = (0, 0.8, 0.6), E = (0, 0, 1): N.L = 0.28 > 0, H = (0, 0.8, 1.6) / |..| and
// N.H = -0.1788854. GLSL leaves pow of a negative base undefined, and pow(0, 0) too:
//   shininess 0:   the factor is 1 (pow(0, 0) = 1 after the clamp): Md N.L + Ms = 0.14 + 1 = 1.14
//   shininess 0.5: the base is clamped to 0, pow(0, 0.5) = 0: Md N.L = 0.14
TEST(Conventions, ThePowBaseIsClampedAndShininessZeroGivesOne) {
  const std::vector<Light> lights = {directional({0, 0.8, 0.6})};
  for (const auto& [shininess, expected] : {std::pair{0.0f, 1.14}, std::pair{0.5f, 0.14}}) {
    Scene s = bare_quad(shininess, 1.0f);
    s.objects[0].mesh.normals.assign(4, glm::vec3(0.0f, 0.8f, -0.6f));
    EXPECT_NEAR(centre(test::render_variant("pixel", s, lights, kSize)), expected, 1e-6) << "shininess " << shininess;
    EXPECT_NEAR(reference_centre(s, lights), expected, 2e-7) << "shininess " << shininess;  // stored as float
  }
  // The reference's rule itself, including a base rounded past 1, which llvmpipe never gives the
  // shaders here (N.H = 1 comes out exact at N = H = (0, 0, 1)), so the GLSL's upper clamp has no pixel test.
  EXPECT_EQ(specular_power(0.0, 0.0), 1.0);
  EXPECT_EQ(specular_power(-0.5, 0.0), 1.0);
  EXPECT_EQ(specular_power(0.0, 1e-3), 0.0);
  EXPECT_EQ(specular_power(-0.5, 2.0), 0.0);
  EXPECT_EQ(specular_power(1.0 + 1e-9, 1e4), 1.0);
  Scene s = bare_quad(1e4f, 1.0f);  // N = H = (0, 0, 1), shininess 1e4: Md N.L + Ms = 1.5
  EXPECT_NEAR(centre(test::render_variant("pixel", s, {directional({0, 0, 1})}, kSize)), 1.5, 1e-6);
}

// A scene 1e7 units from the origin renders like one at it: positions reach the GPU relative to the eye.
// Light at (0, 0, 2) from tests/gl/variants_test.cpp's first case: 0.32 at the centre.
TEST(Conventions, AFarSceneRendersLikeOneAtTheOrigin) {
  Scene s = test::quad_scene(16);
  const glm::dvec3 far(1e7, -3e7, 2e7);
  s.objects[0].origin = far;
  s.camera.position += far;
  s.camera.target += far;
  auto lights = test::quad_lights({0, 0, 2});
  lights[0].position += far;
  const ImageRgbaF gpu = test::render_variant("pixel", s, lights, kSize);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(centre(gpu, c), 0.32, 2e-6);
}

// --guards auto compiles a guard only where the scene can reach its trap; the ordinary quad needs
// none, and a light on the surface or opposing normals bring theirs in (through the sweep, results.csv
// records them: tests/app/stress_test.cpp).
TEST(Conventions, GuardsAreCompiledWhereTheSceneCanReachTheirTrap) {
  test::egl();
  auto guards = [](const Scene& s, const std::vector<Light>& lights, bool all) {
    FrameOptions sw;
    sw.switches.all_guards = all;
    return render_scored_frame(*find_variant("pixel"), s, lights, kSize, kSize, sw).stats.guards;
  };
  Scene s = bare_quad(16.0f, 0.5f);
  s.min_light_distance = 1e-5 * std::sqrt(2.0);
  const std::vector<Light> ordinary = test::quad_lights({0, 0, 2});
  EXPECT_EQ(guards(s, ordinary, false), "");
  EXPECT_EQ(guards(s, ordinary, true), "min-light-distance;vanishing-normals");
  Light on_surface = ordinary[0];
  on_surface.position = glm::dvec3(0.5, 0.5, 0.0);
  EXPECT_EQ(guards(s, {on_surface}, false), "min-light-distance");
  s.objects[0].mesh.normals = {{-1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {-1, 0, 0}};
  EXPECT_EQ(guards(s, ordinary, false), "vanishing-normals");
}

}  // namespace
}  // namespace shadebench
