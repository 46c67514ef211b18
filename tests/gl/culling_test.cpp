// Light and frustum culling through the real pipeline: what they leave out changes the image by less
// than docs/design.md, Light culling, promises (1/255), and they do leave something out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scenes/generators.h"
#include "scenes/light_culling.h"
#include "scenes/scene_spec.h"
#include "tests/support/gl.h"
#include "variants/scored_frame.h"

namespace shadebench {
namespace {

float max_abs_difference(const ImageRgbaF& a, const ImageRgbaF& b) {
  float m = 0.0f;
  for (size_t i = 0; i < a.pixels.size(); ++i) m = std::max(m, std::abs(a.pixels[i] - b.pixels[i]));
  return m;
}

ScoredFrame render(const char* variant, const Scene& s, const std::vector<Light>& lights, int w, int h, bool cull, bool frustum) {
  test::egl();
  RenderSwitches sw;
  sw.cull_lights = cull, sw.frustum_cull = frustum;
  return render_scored_frame(*find_variant(variant), s, lights, w, h, sw);
}

// A 6 x 6 field under 96 ranged lights: each object evaluates a few of them, and the culled frame is
// the unculled one (a range's window is 0 beyond it: only float rounding could differ).
TEST(LightCulling, RangedLightsCulledRenderTheUnculledImage) {
  SceneSpec spec = load_scene_spec("field");
  spec.generator_params["grid"] = {6, 6};
  const Scene s = build_scene(spec, 20000);
  const std::vector<Light> lights = scene_lights(spec, 96, s);
  for (const char* variant : {"simple", "vertex", "pixel"}) {
    SCOPED_TRACE(variant);
    const ScoredFrame culled = render(variant, s, lights, 160, 90, true, true), all = render(variant, s, lights, 160, 90, false, true);
    EXPECT_LE(max_abs_difference(culled.color, all.color), 1e-6f);
    const auto& per = culled.stats.lights_per_object;
    ASSERT_EQ(per.size(), s.objects.size());
    EXPECT_LT(*std::max_element(per.begin(), per.end()), 40u);  // each object sees a few of the 96
    for (uint32_t n : all.stats.lights_per_object) EXPECT_EQ(n, 96u);
    EXPECT_NE(culled.stats.draw_note.find("(culled)"), std::string::npos) << culled.stats.draw_note;
  }
}

// Unranged lights, k = (1, 0, 1), two of them: R = sqrt(1.3 * 2 * 255 - 1) = 25.7. One sits just over
// the first quad, the other 150 behind it, over a large quad 200 back (radius 113): each quad is
// shaded by its own light only. What that drops (the other light's tail, about 1.3 / 22500 on the
// first quad) stays within the 1/255 budget, and is not nothing.
TEST(LightCulling, UnrangedTailsDroppedStayWithinTheBudget) {
  Scene s = test::quad_scene(16);
  s.objects.push_back(s.objects[0]);
  s.objects[1].origin = glm::dvec3(0, 0, -200);
  for (auto& p : s.objects[1].mesh.positions) p *= 80.0f;  // large enough to cover pixels from 205 away
  s.objects[1].surface = NoAnalyticSurface{};
  s.camera.far_plane = 400.0;
  Light near;
  near.position = glm::dvec3(0, 0, 0.5), near.attenuation = glm::vec3(1, 0, 1);
  near.ambient = glm::vec3(0.2f), near.diffuse = glm::vec3(1.0f), near.specular = glm::vec3(1.0f);
  Light far = near;
  far.position = glm::dvec3(0, 0, -150);
  const std::vector<Light> lights = {near, far};
  const ScoredFrame culled = render("pixel", s, lights, 65, 65, true, true), all = render("pixel", s, lights, 65, 65, false, true);
  EXPECT_EQ(culled.stats.lights_per_object, (std::vector<uint32_t>{1, 1}));
  const float d = max_abs_difference(culled.color, all.color);
  EXPECT_GT(d, 0.0f);
  EXPECT_LE(d, 1.0f / 255.0f);
}

// An object behind the camera is not drawn under frustum culling, and the image is the same.
TEST(FrustumCulling, AnObjectOutOfViewIsNotDrawnAndTheImageIsTheSame) {
  Scene s = test::quad_scene(16);
  s.objects.push_back(s.objects[0]);
  s.objects[1].origin = glm::dvec3(0, 0, 8);  // behind the eye at z = 5
  const auto lights = test::quad_lights({0, 0, 2});
  for (const char* variant : {"pixel", "lightmap"}) {
    const ScoredFrame on = render(variant, s, lights, 65, 65, true, true), off = render(variant, s, lights, 65, 65, true, false);
    EXPECT_NE(on.stats.draw_note.find("1 of 2 objects drawn"), std::string::npos) << on.stats.draw_note;
    EXPECT_NE(off.stats.draw_note.find("2 of 2 objects drawn"), std::string::npos) << off.stats.draw_note;
    EXPECT_EQ(max_abs_difference(on.color, off.color), 0.0f) << variant;
    double lit = 0.0;
    for (size_t i = 0; i < on.color.pixels.size(); i += 4) lit += on.color.pixels[i];
    EXPECT_GT(lit, 50.0) << variant;
  }
}

}  // namespace
}  // namespace shadebench
