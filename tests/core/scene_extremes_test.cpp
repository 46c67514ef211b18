// Scene files at the edges of what they accept: explicit light lists, placement, the widened ranges the
// stress suite needs, and zero-length normals in an OBJ file.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "harness/core/input_error.h"
#include "harness/core/reference/stress_reference.h"
#include "scenes/generators.h"
#include "scenes/obj_loader.h"
#include "scenes/resolved_scene.h"
#include "scenes/scene_spec.h"
#include "scenes/trap_checks.h"
#include "tests/support/scenes.h"

namespace shadebench {
namespace {

TEST(SceneFile, AcceptsTheExtremeValidValues) {
  const SceneSpec spec = parse_scene_spec(R"({
    "generator": "spheres",
    "camera": {"position": [1e7, 1.0000075e7, 1.00001e7], "target": [1e7, 1e7, 1e7], "near": 1e-4, "far": 1e6},
    "placement": {"offset": [1e7, 1e7, 1e7], "scale": 1e-4},
    "params": {"sphere_material": {"shininess": 1e4}, "ground_material": {"shininess": 0}},
    "lights": {"list": [
      {"position": [1e7, 1.0000005e7, 1e7], "attenuation": [1e-30, 0, 1e30], "diffuse": 1e6, "specular": 1e-6},
      {"type": "directional", "direction": [0, 2, 0], "ambient": [0, 0.5, 1]}]}})",
                                          "extremes.json", ".");
  ASSERT_TRUE(spec.camera.has_value());
  EXPECT_EQ(spec.camera->position, glm::dvec3(1e7, 1.0000075e7, 1.00001e7));  // in double: no float rounding
  EXPECT_FLOAT_EQ(spec.camera->near_plane, 1e-4f);
  EXPECT_EQ(spec.placement.scale, 1e-4);
  ASSERT_TRUE(spec.light_list.has_value());
  ASSERT_EQ(spec.light_list->size(), 2u);
  EXPECT_EQ(spec.lights, 2u);
  const Light& p = (*spec.light_list)[0];
  EXPECT_EQ(p.type, Light::Type::Point);
  EXPECT_EQ(p.position, glm::dvec3(1e7, 1.0000005e7, 1e7));
  EXPECT_EQ(p.attenuation, glm::vec3(1e-30f, 0.0f, 1e30f));
  EXPECT_EQ(p.diffuse, glm::vec3(1e6f));
  EXPECT_EQ(p.specular, glm::vec3(1e-6f));
  EXPECT_EQ(p.ambient, glm::vec3(0.0f));  // explicit lights: what is not given is 0 ambient, 1 diffuse and specular
  const Light& d = (*spec.light_list)[1];
  EXPECT_EQ(d.type, Light::Type::Directional);
  EXPECT_EQ(d.position, glm::dvec3(0, 1, 0));  // normalised
  EXPECT_EQ(d.diffuse, glm::vec3(1.0f));
  // Built: the placement moves and scales the geometry; the explicit camera and lights stay as given.
  const Scene s = build_scene(spec, 2000);
  EXPECT_FLOAT_EQ(s.objects[1].material.shininess, 1e4f);
  EXPECT_EQ(s.objects[1].origin, glm::dvec3(1e7));
  const auto& sphere = std::get<AnalyticSphere>(s.objects[1].surface);
  EXPECT_NEAR(sphere.radius, 1e-4, 1e-18);
  EXPECT_EQ(sphere.center, glm::dvec3(1e7 - 3e-4, 1e7 + 1e-4, 1e7 - 3e-4));
  const std::vector<Light> lights = scene_lights(spec, 7, s);  // the count is the list's, not 7
  ASSERT_EQ(lights.size(), 2u);
  EXPECT_EQ(lights[0].diffuse, glm::vec3(1e6f));  // no 1/N scaling
  // d_min: 1e-5 of the bounding radius (x, z in [-6, 6] and y in [0, 2], scaled by 1e-4)
  EXPECT_NEAR(s.min_light_distance / (kMinLightDistanceFraction * scene_bounds(s).radius()), 1.0, 1e-12);
  EXPECT_NEAR(scene_bounds(s).radius(), 1e-4 * std::sqrt(36.0 + 36.0 + 1.0), 1e-8);  // double at 1e7: 2e-9
}

TEST(SceneFile, ExplicitLightsTakeNoLayoutScaling) {
  // The same light through the seeded rig would be scaled by 1/N and its k1, k2 by the scene's size.
  const SceneSpec spec = parse_scene_spec(
      R"({"generator": "spheres", "lights": {"list": [{"position": [1, 2, 3], "attenuation": [1, 0.5, 0.25], "diffuse": 2}]}})",
      "list.json", ".");
  const Scene s = build_scene(spec, 2000);
  const auto lights = scene_lights(spec, 1, s);
  EXPECT_EQ(lights[0].attenuation, glm::vec3(1.0f, 0.5f, 0.25f));
  EXPECT_EQ(lights[0].diffuse, glm::vec3(2.0f));
}

TEST(SceneFile, MaterialsByObjectName) {
  const SceneSpec spec =
      parse_scene_spec(R"({"generator": "spheres", "materials": {"sphere4": {"shininess": 500, "diffuse": [0, 1, 0]}}})", "m.json", ".");
  const Scene s = build_scene(spec, 2000);
  EXPECT_FLOAT_EQ(s.objects[5].material.shininess, 500.0f);  // objects: ground, sphere0..8
  EXPECT_EQ(s.objects[5].material.diffuse, glm::vec3(0, 1, 0));
  EXPECT_EQ(s.objects[5].material.specular, glm::vec3(0.5f));  // the rest stays the generator's
  EXPECT_FLOAT_EQ(s.objects[4].material.shininess, 32.0f);
  const SceneSpec typo = parse_scene_spec(R"({"generator": "spheres", "materials": {"sphere9": {"shininess": 5}}})", "t.json", ".");
  try {
    (void)build_scene(typo, 2000);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'materials.sphere9': the scene has no object of that name"), std::string::npos) << e.what();
  }
}

TEST(ObjLoader, AZeroLengthNormalBecomesTheFacesNormal) {
  const std::string dir = test::temp_dir("zero-normal");
  // One triangle in the plane x + y + z = 1, counter-clockwise seen from (1, 1, 1): face normal (1, 1, 1) / sqrt 3.
  std::ofstream(dir + "/t.obj") << "v 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 0\nvn 0 0 1\nf 1//1 2//2 3//1\n";
  const Mesh m = load_obj(dir + "/t.obj");
  ASSERT_EQ(m.normals.size(), 3u);
  const float k = 1.0f / std::sqrt(3.0f);
  for (size_t i : {0u, 2u})  // the corners given (0, 0, 0)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(m.normals[i][c], k, 1e-7f);
  EXPECT_EQ(m.normals[1], glm::vec3(0, 0, 1));  // a given unit normal is kept
}

// The allowance of one shading point, worked by hand: a directional light along N (N.L = 1), diffuse
// only, Ld = 1, Md = 0.5, no interpolation. N.L may err by 2 ULP for L's normalisation and 2 for N's:
// 4 ULP = 8 u = 8 * 2^-24, times Ld Md: 0.5 * 8 * 2^-24 = 2.3841858e-7 (att = 1 exactly: no division).
TEST(StressReference, AllowanceOfADirectionalDiffusePoint) {
  Material m;
  m.ambient = glm::vec3(0.0f);
  m.diffuse = glm::vec3(0.5f);
  m.specular = glm::vec3(0.0f);
  FrameLight<double> l;
  l.point = false;
  l.position = glm::dvec3(0, 0, 1);
  l.ambient = glm::dvec3(0.0);
  l.diffuse = l.specular = glm::dvec3(1.0);
  const glm::dvec3 a =
      arithmetic_allowance(glm::dvec3(0, 0, -5), glm::dvec3(0, 0, 1), glm::dvec3(0, 0, 1), m, {l}, 0.0, LightingTerms::Lambert, 0.0, 0.0);
  for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(a[c], 0.5 * 8.0 * std::ldexp(1.0, -24));
}

}  // namespace
}  // namespace shadebench

namespace shadebench {
namespace {

// The checks behind --guards auto, on the hand-built quad: they find the traps the conventions tests
// render, and nothing in the ordinary quad.
TEST(TrapChecks, FindVanishingNormalsAndLightsOnSurfaces) {
  Scene s = test::quad_scene(16);
  EXPECT_FALSE(normals_can_vanish(s, 2e-3));  // all four normals (0, 0, 1)
  s.objects[0].mesh.normals = {{-1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {-1, 0, 0}};
  EXPECT_TRUE(normals_can_vanish(s, 2e-3));  // the segment from (-1, 0, 0) to (1, 0, 0) passes through 0
  s.objects[0].mesh.normals = {{-0.6f, 0, 0.8f}, {0.6f, 0, 0.8f}, {0.6f, 0, 0.8f}, {-0.6f, 0, 0.8f}};
  EXPECT_FALSE(normals_can_vanish(s, 2e-3));  // nearest the origin: (0, 0, 0.8)
  EXPECT_TRUE(normals_can_vanish(s, 0.81));
  const auto near = test::quad_lights({0.5f, 0.5f, 1e-4f});  // above the quad, inside its flat box's reach
  EXPECT_TRUE(lights_can_reach_surfaces(s, near, 2e-4));
  EXPECT_FALSE(lights_can_reach_surfaces(s, near, 0.5e-4));
  const auto beside = test::quad_lights({3.0f, 0.0f, 0.0f});  // 2 beyond the box's edge at x = 1
  EXPECT_FALSE(lights_can_reach_surfaces(s, beside, 1.99));
  EXPECT_TRUE(lights_can_reach_surfaces(s, beside, 2.01));
}

}  // namespace
}  // namespace shadebench

namespace shadebench {
namespace {

// A resolved scene reads back to the same scene at the edges: a placed spheres scene with seeded lights
// (their k1, k2 scaled by the size), and one whose framed camera would leave the ranges is refused when
// first built, naming the field, instead of writing a file that cannot be read.
TEST(ResolvedSceneFile, ReadsBackAtTheEdges) {
  const SceneSpec spec = parse_scene_spec(
      R"({"name": "tiny", "generator": "spheres", "triangles": 2000, "placement": {"offset": [1e9, -1e9, 3e8], "scale": 1e-5},
          "lights": {"count": 3, "seed": 7}, "materials": {"sphere2": {"shininess": 1e4}}})",
      "tiny.json", ".");
  const Scene a = build_scene(spec, 2000);
  const auto la = scene_lights(spec, 3, a);
  const std::string text = resolved_scene_json(spec, a, 2000, la).dump(2);
  const SceneSpec again = parse_scene_spec(text, "resolved.json", ".");
  const Scene b = build_scene(again, again.triangles.value_or(0));
  const auto lb = scene_lights(again, 3, b);
  EXPECT_EQ(b.triangle_count(), a.triangle_count());
  EXPECT_EQ(b.camera.position, a.camera.position);
  EXPECT_EQ(b.camera.target, a.camera.target);
  EXPECT_EQ(b.camera.near_plane, a.camera.near_plane);  // double: written and read back exactly
  EXPECT_EQ(b.camera.far_plane, a.camera.far_plane);
  ASSERT_EQ(lb.size(), la.size());
  for (size_t i = 0; i < la.size(); ++i) {
    EXPECT_EQ(lb[i].position, la[i].position);
    EXPECT_EQ(lb[i].attenuation, la[i].attenuation);
    EXPECT_EQ(lb[i].diffuse, la[i].diffuse);
  }
  ASSERT_EQ(b.objects.size(), a.objects.size());
  for (size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_EQ(b.objects[i].origin, a.objects[i].origin);
    EXPECT_EQ(b.objects[i].mesh.positions, a.objects[i].mesh.positions);
    EXPECT_EQ(b.objects[i].material.shininess, a.objects[i].material.shininess);
  }
  EXPECT_EQ(b.min_light_distance, a.min_light_distance);

  // Scaled by 1e-6, the spheres' own near plane (1) lands at 1e-6 and stays; their far plane too.
  const SceneSpec small = parse_scene_spec(R"({"generator": "spheres", "placement": {"scale": 1e-6}})", "small.json", ".");
  EXPECT_NO_THROW((void)build_scene(small, 2000));
  // Scaled by 1e6 from 5e11 away, the spheres' camera stays within 1e12, but a smaller scale of a mesh
  // framed by its own camera can push the near plane under 1e-6: refused, naming the placement.
  const std::string dir = test::temp_dir("resolved-edges");
  std::ofstream(dir + "/t.obj") << "v 0 0 0\nv 0.0001 0 0\nv 0 0.0001 0\nf 1 2 3\n";
  const SceneSpec mesh =
      parse_scene_spec(R"({"generator": "mesh", "params": {"file": "t.obj"}, "placement": {"scale": 1e-3}})", dir + "/m.json", dir);
  try {
    (void)build_scene(mesh, 0);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'placement': the generator's camera, placed, breaks camera.near's rule"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace shadebench
