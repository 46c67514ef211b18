// The reference renderer against closed forms, the mesh caster against the exact sphere, and the disk
// cache. (The variants' convergence towards it runs through the whole pipeline: tests/app/pipeline_test.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "harness/core/metrics/image_metrics.h"
#include "harness/core/reference/reference_cache.h"
#include "harness/core/reference/reference_renderer.h"
#include "scenes/generators.h"
#include "scenes/scene_spec.h"
#include "scenes/tessellate.h"
#include "tests/support/scenes.h"

namespace shadebench {
namespace {

// The values of the closed form below, exact in float.
Material closed_form_material() {
  Material m;
  m.ambient = glm::vec3(0.25f), m.diffuse = glm::vec3(0.5f), m.specular = glm::vec3(0.5f), m.shininess = 16;
  return m;
}
Light closed_form_light() {
  Light l;
  l.position = glm::vec3(0, 0, 3), l.attenuation = glm::vec3(1, 0.5f, 0.25f);
  l.ambient = glm::vec3(0.25f), l.diffuse = glm::vec3(0.75f), l.specular = glm::vec3(0.5f);
  return l;
}

TEST(Reference, NearestPointOfASphereToALightMatchesTheClosedForm) {
  // Unit sphere at the origin, one light at (0, 0, 3), camera at (0, 0, 5). At the sphere's point
  // nearest the light, p = (0, 0, 1): N = L = E = H = (0, 0, 1), d = 2, k = (1, 0.5, 0.25):
  // att = 1 / (1 + 0.5 * 2 + 0.25 * 4) = 1/3. With values exact in float (G = 0.125, Ma = 0.25,
  // Md = 0.5, Ms = 0.5, s = 16, La = 0.25, Ld = 0.75, Ls = 0.5), by hand:
  // C = G Ma + att (La Ma + Ld Md N.L + Ls Ms (N.H)^s) = 0.03125 + (0.0625 + 0.375 + 0.25) / 3
  //   = 0.03125 + 0.6875 / 3 = 0.260416666666666...
  const Material m = closed_form_material();
  Light l = closed_form_light();
  const double expected = 0.26041666666666667;
  glm::dvec3 c = shade_exact({0, 0, 1}, {0, 0, 1}, {0, 0, 5}, m, glm::dvec3(0.125), {l});
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], expected, 1e-9);

  // The same through the ray caster: the centre pixel of an odd-sized image looks at (0, 0, 1).
  Scene s;
  SceneObject o;
  o.name = "sphere";
  o.material = m;
  o.surface = AnalyticSphere{glm::dvec3(0), 1.0};
  s.objects.push_back(o);
  s.global_ambient = glm::vec3(0.125f);
  s.camera.position = glm::vec3(0, 0, 5), s.camera.target = glm::vec3(0), s.camera.fov_y_degrees = 30;
  ReferenceImage img = render_reference(s, {l}, 33, 33, 1);
  const float* centre = &img.color.pixels[(16 * 33 + 16) * 4];
  EXPECT_NEAR(centre[0], expected, 3e-8);  // stored as float: within half an ulp of 0.26
  EXPECT_EQ(img.ids.ids[16 * 33 + 16], 1);
  EXPECT_EQ(img.ids.ids[0], 0);
  EXPECT_EQ(img.color.pixels[0], 0.0f);
}

// A ranged light: att times (1 - (d/R)^4)^2 within R, 0 beyond. The sphere's nearest point above, with
// R = 4: x = d/R = 1/2, window (1 - 1/16)^2 = 225/256, so C = 0.03125 + (0.6875 / 3) (225/256)
// = 0.2326660156...; with R = 2 (d = R) and R = 1.5 the light gives nothing: C = G Ma = 0.03125.
TEST(Reference, ARangedLightFadesToNothingAtItsRange) {
  const Material m = closed_form_material();
  Light l = closed_form_light();
  const struct {
    double range, expected;
  } cases[] = {{4.0, 0.03125 + 0.6875 / 3.0 * 225.0 / 256.0}, {2.0, 0.03125}, {1.5, 0.03125}, {0.0, 0.26041666666666667}};
  for (const auto& c : cases) {
    l.range = c.range;
    const glm::dvec3 v = shade_exact({0, 0, 1}, {0, 0, 1}, {0, 0, 5}, m, glm::dvec3(0.125), {l});
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(v[k], c.expected, 1e-12) << "range " << c.range;
  }
}

TEST(Reference, SpecularOnlyWhereTheLightReachesTheFront) {
  Material m;
  m.ambient = glm::vec3(0.2f), m.diffuse = glm::vec3(0.6f), m.specular = glm::vec3(0.5f), m.shininess = 1;
  Light l;
  l.position = glm::vec3(0, 1.5f, -2), l.attenuation = glm::vec3(1, 0.5f, 0.25f);
  l.ambient = glm::vec3(0.3f), l.diffuse = glm::vec3(0.9f), l.specular = glm::vec3(0.6f);
  // At (0,0,0) facing +z, the light behind: ambient only, 0.02 + 0.06 / 3.8125 (as tests/variants_test.cpp).
  glm::dvec3 c = shade_exact({0, 0, 0}, {0, 0, 1}, {0, 0, 5}, m, glm::dvec3(0.1f), {l});
  EXPECT_NEAR(c.x, 0.1f * 0.2f + (0.3f * 0.2f) / (1.0 + 0.5 * 2.5 + 0.25 * 6.25), 1e-9);
}

TEST(Reference, SupersamplingAveragesStratifiedSamples) {
  Scene s = build_scene(load_scene_spec("spheres"), 1000);
  auto lights = layout_lights(load_scene_spec("spheres").light_rig, 1, s);
  ReferenceImage one = render_reference(s, lights, 64, 36, 1), four = render_reference(s, lights, 64, 36, 4);
  // Inside a flat-ish region both agree closely; along silhouettes the 4x4 image blends.
  double diff = 0.0;
  for (size_t i = 0; i < one.color.pixels.size(); ++i) diff = std::max(diff, std::abs(double(one.color.pixels[i]) - four.color.pixels[i]));
  EXPECT_GT(diff, 0.01);                 // edges differ
  EXPECT_EQ(one.ids.ids, four.ids.ids);  // ids come from the pixel centre either way
}

TEST(Reference, MeshesAreCastWithEmbreeAndAgreeWithTheExactSphere) {
  // A tessellated sphere handed over as a plain mesh (no analytic surface) against the exact sphere:
  // the same picture up to the tessellation's own error.
  Scene exact;
  SceneObject o;
  o.name = "sphere";
  o.material.ambient = glm::vec3(0.2f), o.material.diffuse = glm::vec3(0.7f), o.material.specular = glm::vec3(0.3f);
  o.material.shininess = 8;
  o.mesh = tessellate_sphere(glm::vec3(0), 1.0f, 128);
  o.surface = AnalyticSphere{glm::dvec3(0), 1.0};
  exact.objects.push_back(o);
  exact.camera.position = glm::vec3(0, 0, 4), exact.camera.target = glm::vec3(0), exact.camera.fov_y_degrees = 40;
  Scene mesh = exact;
  mesh.objects[0].surface = NoAnalyticSurface{};
  auto lights = layout_lights(LightRig{}, 2, exact);
  ReferenceImage a = render_reference(exact, lights, 96, 96, 1), b = render_reference(mesh, lights, 96, 96, 1);
  ErrorMetrics e = compare_images(b.color, b.ids, a.color, a.ids);
  EXPECT_GT(e.interior_pixels, 3000u);
  EXPECT_GT(e.interior_psnr_db, 60.0);         // 128 rings: normals interpolated to ~1e-4
  EXPECT_LT(e.coverage_mismatch_pixels, 40u);  // only along the polygonal silhouette
}

TEST(ReferenceCache, RoundTripsAndRejectsTruncatedOrForeignFiles) {
  std::string dir = test::temp_dir("refcache");
  ReferenceCache cache(dir);
  ReferenceImage img;
  img.color = {4, 2, std::vector<float>(32, 0.5f)};
  img.ids = {4, 2, std::vector<int32_t>(8, 3)};
  cache.store(42, img);
  auto back = cache.load(42, 4, 2);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->color.pixels, img.color.pixels);
  EXPECT_EQ(back->ids.ids, img.ids.ids);
  EXPECT_FALSE(cache.load(42, 4, 3).has_value());  // another size
  EXPECT_FALSE(cache.load(43, 4, 2).has_value());  // absent
  // Truncated: never trusted.
  std::filesystem::resize_file(cache.path_for(42), std::filesystem::file_size(cache.path_for(42)) - 5);
  EXPECT_FALSE(cache.load(42, 4, 2).has_value());
  // A flipped payload byte fails the checksum; a foreign version fails the header.
  cache.store(42, img);
  {
    std::fstream f(cache.path_for(42), std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(-3, std::ios::end);
    f.put('\x7f');
  }
  EXPECT_FALSE(cache.load(42, 4, 2).has_value());
  cache.store(42, img);
  {
    std::fstream f(cache.path_for(42), std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(8);
    f.put('\x09');  // format version field
  }
  EXPECT_FALSE(cache.load(42, 4, 2).has_value());
}

TEST(ReferenceCache, KeyChangesWithEveryInputAndNotWithTessellation) {
  SceneSpec spec = load_scene_spec("spheres");
  Scene a = build_scene(spec, 1000), b = build_scene(spec, 40000);
  auto lights = layout_lights(spec.light_rig, 8, a);
  // The analytic spheres are the surface: the tessellation does not change the reference.
  EXPECT_EQ(reference_key(a, lights, 64, 36, 1), reference_key(b, lights, 64, 36, 1));
  EXPECT_NE(reference_key(a, lights, 64, 36, 1), reference_key(a, lights, 64, 36, 2));
  EXPECT_NE(reference_key(a, lights, 64, 36, 1), reference_key(a, lights, 64, 37, 1));
  auto fewer = layout_lights(spec.light_rig, 7, a);
  EXPECT_NE(reference_key(a, lights, 64, 36, 1), reference_key(a, fewer, 64, 36, 1));
  Scene c = a;
  c.objects[3].material.shininess = 33;
  EXPECT_NE(reference_key(a, lights, 64, 36, 1), reference_key(c, lights, 64, 36, 1));
  auto ranged = lights;
  ranged[2].range = 5.0;
  EXPECT_NE(reference_key(a, lights, 64, 36, 1), reference_key(a, ranged, 64, 36, 1));
}

}  // namespace
}  // namespace shadebench
