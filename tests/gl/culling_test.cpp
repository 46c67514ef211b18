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

ScoredFrame render(const char* variant, const Scene& s, const std::vector<Light>& lights, int w, int h, bool cull, bool frustum,
                   DrawPath path = DrawPath::Arrays) {
  test::egl();
  FrameOptions sw;
  sw.switches.cull_lights = cull, sw.switches.frustum_cull = frustum, sw.draw_path = path;
  return render_scored_frame(*find_variant(variant), s, lights, w, h, sw);
}

// A 6 x 6 field under 32 ranged lights: each object evaluates a few of them, and the culled frame is
// the unculled one (a range's window is 0 beyond it: only float rounding could differ), on both draw
// paths (per-object draws of vertices and of indices).
TEST(LightCulling, RangedLightsCulledRenderTheUnculledImage) {
  SceneSpec spec = load_scene_spec("field");
  spec.generator_params["grid"] = {6, 6};
  const Scene s = build_scene(spec, 20000);
  const std::vector<Light> lights = scene_lights(spec, 32, s);
  for (const char* variant : {"simple", "vertex", "pixel"}) {
    SCOPED_TRACE(variant);
    const ScoredFrame all = render(variant, s, lights, 160, 90, false, true);
    for (DrawPath path : {DrawPath::Arrays, DrawPath::Elements}) {
      const ScoredFrame culled = render(variant, s, lights, 160, 90, true, true, path);
      EXPECT_LE(max_abs_difference(culled.color, all.color), 1e-6f) << to_string(path);
      const auto& per = culled.stats.lights_per_object;
      ASSERT_EQ(per.size(), s.objects.size());
      EXPECT_LT(*std::max_element(per.begin(), per.end()), 16u);  // each object sees a few of the 32
      EXPECT_GT(*std::max_element(per.begin(), per.end()), 0u);
      EXPECT_NE(culled.stats.draw_note.find("(culled)"), std::string::npos) << culled.stats.draw_note;
    }
  }
}

// Unranged lights: four lights of colour 1 with k = (1, 0, 1) on the quad's axis, each just beyond its
// influence radius R of the quad (R + its bounding radius sqrt 2 from the centre), where
// L = E = H = N. The centre pixel loses all four: 4 att(D) C with C = Ma + Md + Ms = 1.3, which the
// radius makes at most 1/255 (4 shares of 1/(255 * 4)), and, the lights being only sqrt 2 past it,
// close to that: att(D) / att(R) = (1 + R^2) / (1 + D^2), about 0.89 here. A radius too small would
// drop more than 1/255; one too large would drop nothing.
TEST(LightCulling, UnrangedTailsDroppedStayWithinTheBudgetAndNearIt) {
  Scene s = test::quad_scene(16);
  s.camera.far_plane = 100.0;
  Light l;
  l.attenuation = glm::vec3(1, 0, 1), l.ambient = glm::vec3(1.0f), l.diffuse = glm::vec3(1.0f), l.specular = glm::vec3(1.0f);
  const double r = influence_radius(l, s, 4);
  EXPECT_NEAR(r, std::sqrt(1.3 * 4 * 255 - 1), 1e-3);  // by hand: 1 + R^2 = 255 N C
  l.position = glm::dvec3(0, 0, r + std::sqrt(2.0) + 1e-3);
  const std::vector<Light> lights(4, l);
  const ScoredFrame culled = render("pixel", s, lights, 65, 65, true, true), all = render("pixel", s, lights, 65, 65, false, true);
  EXPECT_EQ(culled.stats.lights_per_object, (std::vector<uint32_t>{0}));
  const size_t centre = (32 * 65 + 32) * 4;
  for (int ch = 0; ch < 3; ++ch) {
    const double dropped = all.color.pixels[centre + ch] - culled.color.pixels[centre + ch];
    EXPECT_LE(dropped, 1.0 / 255.0) << ch;
    EXPECT_GT(dropped, 0.85 / 255.0) << ch;
    EXPECT_NEAR(culled.color.pixels[centre + ch], 0.02, 1e-6);  // G Ma alone
  }
  EXPECT_LE(max_abs_difference(culled.color, all.color), 1.0f / 255.0f);
  // The approximations whose shaders declare per-light varyings compile without lights too: G Ma alone.
  for (const char* variant : {"lecture", "pixel-interpolated-distance"}) {
    const ScoredFrame none = render(variant, s, lights, 65, 65, true, true);
    EXPECT_EQ(none.stats.lights_per_object, (std::vector<uint32_t>{0})) << variant;
    EXPECT_NEAR(none.color.pixels[centre], 0.02, 1e-6) << variant;
  }
}

// An object behind the camera is not drawn under frustum culling (the note counts it; GL would clip it
// anyway, so the image is the same, which is the point: culling changes no pixel).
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
