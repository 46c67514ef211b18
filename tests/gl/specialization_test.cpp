// --specialize: the uniform path (lights and materials read from buffers) and the constant path (their
// values folded into the program) render the lecture's values, and the same image as each other.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "harness/core/image_io.h"
#include "scenes/scene_spec.h"
#include "tests/support/gl.h"

namespace shadebench {
namespace {

constexpr int kSize = 65;

Light point(glm::vec3 p, glm::vec3 la, glm::vec3 ld, glm::vec3 ls, glm::vec3 k) {
  Light l;
  l.type = Light::Type::Point, l.position = p, l.ambient = la, l.diffuse = ld, l.specular = ls, l.attenuation = k;
  return l;
}

// The lights of tests/fixtures/lights/twelve_lights.py, which works out the expected pixels.
std::vector<Light> twelve_lights() {
  std::vector<Light> l = {
      point({0.5, 0.25, 2.0}, {0.02, 0.03, 0.01}, {0.30, 0.20, 0.10}, {0.25, 0.5, 0.125}, {1.0, 0.5, 0.25}),
      point({-1.5, 0.75, 1.25}, {0.01, 0.01, 0.02}, {0.10, 0.40, 0.20}, {0.5, 0.25, 0.25}, {1.0, 0.0, 0.5}),
      point({0.0, -2.0, 3.0}, {0.0, 0.0, 0.0}, {0.25, 0.25, 0.5}, {0.125, 0.125, 0.25}, {0.5, 0.25, 0.0625}),
      point({2.5, 2.5, 0.5}, {0.03, 0.02, 0.01}, {0.5, 0.125, 0.25}, {0.0, 0.5, 0.0}, {1.0, 0.125, 0.125}),
      point({-0.25, -0.5, 4.0}, {0.015625, 0.03125, 0.0}, {0.0625, 0.125, 0.1875}, {0.25, 0.25, 0.25}, {2.0, 0.0, 0.0}),
      point({0.0, 1.0, -1.5}, {0.05, 0.05, 0.05}, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}, {1.0, 0.25, 0.25}),
      point({1.0, -1.0, 1.0}, {0.01, 0.0, 0.02}, {0.2, 0.3, 0.4}, {0.3, 0.2, 0.1}, {1.0, 1.0, 0.0}),
      point({-2.0, -2.0, 2.0}, {0.0, 0.02, 0.0}, {0.4, 0.1, 0.3}, {0.2, 0.4, 0.6}, {0.25, 0.0, 0.125}),
      point({0.75, 0.0, 0.75}, {0.02, 0.02, 0.02}, {0.15, 0.15, 0.3}, {0.1, 0.1, 0.1}, {1.0, 2.0, 1.0}),
      point({0.0, 0.0, 6.0}, {0.0, 0.01, 0.01}, {0.6, 0.5, 0.4}, {0.4, 0.5, 0.6}, {1.0, 0.0, 0.03125}),
      point({-0.5, 1.5, 2.5}, {0.01, 0.01, 0.01}, {0.05, 0.1, 0.15}, {0.75, 0.5, 0.25}, {0.5, 0.5, 0.5}),
  };
  Light d;
  d.type = Light::Type::Directional, d.position = {1.0, 2.0, 2.0};
  d.ambient = {0.01, 0.02, 0.03}, d.diffuse = {0.1, 0.05, 0.2}, d.specular = {0.2, 0.1, 0.05};
  l.push_back(d);
  return l;
}

// 11 point lights (one behind the quad) and a directional one, each channel different: the centre pixel
// through the uniform block is the independent script's value, for every variant that reads lights.
TEST(TwelveLights, TheUniformBlockGivesTheHandWorkedPixel) {
  const Scene s = test::quad_scene(16);
  const struct {
    const char* variant;
    double rgb[3];
  } cases[] = {{"pixel", {0.812545885162648, 0.787410320425113, 0.898968603354942}},
               {"vertex", {0.699362239568357, 0.643527109773429, 0.828272851109957}},
               {"simple", {0.512941935838776, 0.408840787969009, 0.560672306495289}}};
  for (const auto& c : cases)
    for (Specialization path : {Specialization::Uniform, Specialization::Constant}) {
      SCOPED_TRACE(std::string(c.variant) + ", " + to_string(path));
      const ImageRgbaF img = test::render_variant(c.variant, s, twelve_lights(), kSize, path);
      for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(img.pixels[(32 * kSize + 32) * 4 + ch], c.rgb[ch], 4e-6) << "channel " << ch;
    }
}

// A ranged light (tests/core/reference_test.cpp derives the window): the quad's centre at d = 2 from
// the light of tests/gl/variants_test.cpp (0.32 unranged) with R = 4 gets 0.02 + 0.9 / 3 * 225/256 =
// 0.28367188; with R = 1.5 the light is beyond reach and only G Ma = 0.02 is left.
TEST(LightRange, TheWindowReachesTheGpuThroughBothPaths) {
  const Scene s = test::quad_scene(16);
  for (double range : {4.0, 1.5}) {
    std::vector<Light> lights = test::quad_lights({0, 0, 2});
    lights[0].range = range;
    const double expected = range == 4.0 ? 0.02 + 0.3 * 225.0 / 256.0 : 0.02;
    for (Specialization path : {Specialization::Uniform, Specialization::Constant}) {
      const ImageRgbaF img = test::render_variant("pixel", s, lights, kSize, path);
      for (int ch = 0; ch < 3; ++ch)
        EXPECT_NEAR(img.pixels[(32 * kSize + 32) * 4 + ch], expected, 2e-6) << "range " << range << ", " << to_string(path);
    }
  }
}

float max_abs_difference(const ImageRgbaF& a, const ImageRgbaF& b) {
  float m = 0.0f;
  for (size_t i = 0; i < a.pixels.size(); ++i) m = std::max(m, std::abs(a.pixels[i] - b.pixels[i]));
  return m;
}

// Three quads side by side with their own materials: the many-object path (materials indexed by object).
Scene three_quads() {
  Scene s = test::quad_scene(16);
  SceneObject q = s.objects[0];
  s.objects.clear();
  for (int i = 0; i < 3; ++i) {
    SceneObject o = q;
    o.name = "quad" + std::to_string(i);
    o.origin = glm::dvec3(0.7 * (i - 1), 0.3 * (i - 1), -0.5 * i);
    for (auto& p : o.mesh.positions) p *= 0.6f;
    o.material.ambient = glm::vec3(0.1f + 0.1f * i, 0.2f, 0.3f);
    o.material.diffuse = glm::vec3(0.5f, 0.4f + 0.1f * i, 0.3f);
    o.material.specular = glm::vec3(0.2f * i, 0.3f, 0.4f);
    o.material.shininess = 4.0f + 20.0f * i;
    o.surface = NoAnalyticSurface{};  // the GPU does not need the analytic surface
    s.objects.push_back(o);
  }
  return s;
}

// uniform and constant render the same image to 1e-5 for every feature the programs switch on: one
// and many lights, one and many objects, an albedo or none, point lights with and without a
// directional one, in every variant that reads lights. Each of those pairs of settings (a variant with
// a light set, objects with an albedo, ...) meets in some row: a pairwise design, 9 rows of the 36
// combinations (each row compiles its programs afresh on a new machine: about 0.15 s each here).
TEST(Specialization, UniformAndConstantRenderTheSameImage) {
  const std::string png = test::temp_dir("specialization") + "/checker.png";
  std::vector<unsigned char> rgb(8 * 8 * 3);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<unsigned char>((i / 3 + i / 24) % 2 ? 220 : 40 + i % 3 * 30);
  save_png_rgb8(8, 8, rgb, "test texture", png);
  const std::vector<Light> all = twelve_lights();
  const std::vector<Light> one(all.begin(), all.begin() + 1), points(all.begin(), all.begin() + 8),
      with_directional(all.end() - 8, all.end());
  struct Row {
    const char* variant;
    const std::vector<Light>* lights;
    bool many_objects, albedo;
  };
  const Row rows[] = {
      {"simple", &one, false, false}, {"simple", &points, false, false}, {"simple", &with_directional, true, true},
      {"vertex", &one, false, false}, {"vertex", &points, false, true},  {"vertex", &with_directional, true, false},
      {"pixel", &one, true, true},    {"pixel", &points, true, false},   {"pixel", &with_directional, false, false},
  };
  std::set<std::pair<bool, bool>> objects_and_albedo;
  for (const Row& r : rows) {
    objects_and_albedo.insert({r.many_objects, r.albedo});
    Scene s = r.many_objects ? three_quads() : test::quad_scene(16);
    if (r.albedo) {
      s.objects[0].material.albedo_path = png;  // one textured object, the others plain
      s.albedo = {load_albedo_texture(png)};
    }
    SCOPED_TRACE(std::string(r.variant) + (r.many_objects ? ", 3 objects" : ", 1 object") + (r.albedo ? ", albedo" : "") + ", " +
                 std::to_string(r.lights->size()) + (r.lights == &with_directional ? " lights with a directional one" : " point lights"));
    const ImageRgbaF u = test::render_variant(r.variant, s, *r.lights, kSize, Specialization::Uniform);
    const ImageRgbaF c = test::render_variant(r.variant, s, *r.lights, kSize, Specialization::Constant);
    EXPECT_LE(max_abs_difference(u, c), 1e-5f);
    double lit = 0.0;
    for (size_t i = 0; i < u.pixels.size(); i += 4) lit += u.pixels[i];
    EXPECT_GT(lit, 10.0);  // the comparison saw a lit image, not two black ones
  }
  EXPECT_EQ(objects_and_albedo.size(), 4u);  // every pair of those two settings, too
}

}  // namespace
}  // namespace shadebench
