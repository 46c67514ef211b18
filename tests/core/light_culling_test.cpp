// Light culling's geometry, by hand: the influence radius of docs/design.md, Light culling, the
// per-object light lists and the view test.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "scenes/light_culling.h"
#include "tests/support/scenes.h"

namespace shadebench {
namespace {

Light point_light(glm::dvec3 p, glm::vec3 k, float colour) {
  Light l;
  l.position = p, l.attenuation = k, l.ambient = glm::vec3(colour), l.diffuse = glm::vec3(colour), l.specular = glm::vec3(colour);
  return l;
}

// The quad's material (Ma 0.2, Md 0.6, Ms 0.5): a light of colour 1 gives a channel at most
// C = 0.2 + 0.6 + 0.5 = 1.3. With k = (1, 0, 1) and N = 4 unranged lights, the radius solves
// att(R) C = (1/255) / 4: 1 + R^2 = 1.3 * 4 * 255, R = sqrt(1325) = 36.4005...; with k = (1, 2, 0),
// 1 + 2R = 1326, R = 662.5.
TEST(LightCulling, TheInfluenceRadiusKeepsEveryDroppedTailWithinItsShare) {
  const Scene s = test::quad_scene(16);
  EXPECT_NEAR(influence_radius(point_light({0, 0, 0}, {1, 0, 1}, 1.0f), s, 4), std::sqrt(1325.0), 1e-4);
  EXPECT_NEAR(influence_radius(point_light({0, 0, 0}, {1, 2, 0}, 1.0f), s, 4), 662.5, 1e-4);
  // The tail at the radius is exactly its share: att(R) C = 1 / (255 N).
  const double r = influence_radius(point_light({0, 0, 0}, {1, 0, 1}, 1.0f), s, 4);
  EXPECT_NEAR(1.3 / (1.0 + r * r), 1.0 / (255.0 * 4.0), 1e-9);
  Light ranged = point_light({0, 0, 0}, {1, 0, 1}, 1.0f);
  ranged.range = 2.5;
  EXPECT_EQ(influence_radius(ranged, s, 4), 2.5);                                            // nothing lies beyond a range
  EXPECT_TRUE(std::isinf(influence_radius(point_light({0, 0, 0}, {1, 0, 0}, 1.0f), s, 4)));  // no fall-off
  Light sun;
  sun.type = Light::Type::Directional, sun.position = {0, 1, 0};
  EXPECT_TRUE(std::isinf(influence_radius(sun, s, 4)));
  EXPECT_EQ(influence_radius(point_light({0, 0, 0}, {1, 0, 1}, 0.0f), s, 4), 0.0);  // a black light reaches nothing
}

// Two unit quads 10 apart (bounding radius sqrt 2 each); a light of range 3 at 1 above the first
// reaches only it, an unranged one both; --no-cull lists every light everywhere.
TEST(LightCulling, EachObjectListsTheLightsThatReachIt) {
  Scene s = test::quad_scene(16);
  s.objects.push_back(s.objects[0]);
  s.objects[1].origin = glm::dvec3(10, 0, 0);
  Light near = point_light({0, 0, 1}, {1, 0, 1}, 1.0f);
  near.range = 3.0;
  const std::vector<Light> lights = {near, point_light({5, 0, 1}, {1, 0, 0}, 1.0f)};
  const auto lists = light_lists(s, lights, true);
  EXPECT_EQ(lists[0], (std::vector<uint32_t>{0, 1}));
  EXPECT_EQ(lists[1], (std::vector<uint32_t>{1}));
  const auto all = light_lists(s, lights, false);
  EXPECT_EQ(all[1], (std::vector<uint32_t>{0, 1}));
  const auto bounds = object_bounds(s);
  EXPECT_NEAR(bounds[1].center.x, 10.0, 1e-12);
  EXPECT_NEAR(bounds[1].radius, std::sqrt(2.0), 1e-5);
}

// A camera at the origin looking down -z with a 90-degree field of view, near 1, far 100.
TEST(LightCulling, ASphereOutsideTheViewIsNotDrawn) {
  const glm::dmat4 vp =
      glm::perspective(glm::radians(90.0), 1.0, 1.0, 100.0) * glm::lookAt(glm::dvec3(0), glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0));
  EXPECT_TRUE(sphere_in_view(vp, {0, 0, -10}, 1.0));
  EXPECT_FALSE(sphere_in_view(vp, {0, 0, 10}, 1.0));     // behind the eye
  EXPECT_FALSE(sphere_in_view(vp, {0, 0, -200}, 1.0));   // beyond far
  EXPECT_FALSE(sphere_in_view(vp, {15, 0, -10}, 1.0));   // right of the 45-degree side plane (x = 10 there)
  EXPECT_TRUE(sphere_in_view(vp, {10.5, 0, -10}, 1.0));  // straddles it
  EXPECT_TRUE(sphere_in_view(vp, {0, 0, -0.5}, 1.0));    // straddles the near plane (z = -1)
  EXPECT_FALSE(sphere_in_view(vp, {0, 0, 0.5}, 1.0));    // between the eye and the near plane
}

}  // namespace
}  // namespace shadebench
