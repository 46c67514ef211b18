// The cache keys of the reference and the bake (scenes/scene_key.h): for every input, changed alone,
// each key changes exactly when its result reads that input. One table, worked out from what each
// renderer reads: the reference shades everything it sees (not a tessellation that an exact surface
// stands in for); the bake holds no specular and no albedo, in the eye's frame, and covers the texels
// the triangles' chart coordinates reach.
#include <gtest/gtest.h>

#include <functional>

#include "harness/core/reference/reference_renderer.h"
#include "scenes/generators.h"
#include "scenes/scene_spec.h"
#include "tests/support/scenes.h"
#include "variants/lightmap/bake_cache.h"

namespace shadebench {
namespace {

struct Input {
  const char* name;
  std::function<void(Scene&, std::vector<Light>&)> change;
  bool reference_reads, bake_reads;
};

// The room (spheres and rectangles, an albedo texture, shadows) with one mesh object added (the quad
// of tests/support, whose tessellation is its surface).
Scene keyed_scene() {
  Scene room = build_scene(load_scene_spec("room"), 3000);
  SceneObject quad = test::quad_scene(8.0f).objects[0];
  quad.surface = NoAnalyticSurface{};
  quad.origin = glm::dvec3(0, 1, 0);
  room.objects.push_back(quad);
  return room;
}

size_t first_sphere(const Scene& s) {
  for (size_t i = 0; i < s.objects.size(); ++i)
    if (std::holds_alternative<AnalyticSphere>(s.objects[i].surface)) return i;
  return 0;
}
size_t first_textured(const Scene& s) {
  for (size_t i = 0; i < s.objects.size(); ++i)
    if (s.albedo_layer(s.objects[i].material) >= 0 && std::holds_alternative<AnalyticRectangle>(s.objects[i].surface)) return i;
  return 0;
}

const std::vector<Input>& inputs() {
  using S = Scene;
  using L = std::vector<Light>;
  static const std::vector<Input> table = {
      {"G", [](S& s, L&) { s.global_ambient += 0.01f; }, true, true},
      {"d_min", [](S& s, L&) { s.min_light_distance *= 2; }, true, true},
      {"back-face culling", [](S& s, L&) { s.cull_back_faces = !s.cull_back_faces; }, true, true},
      {"shadows", [](S& s, L&) { s.shadows = !s.shadows; }, true, true},
      {"eye", [](S& s, L&) { s.camera.position.x += 0.1; }, true, true},
      {"camera target", [](S& s, L&) { s.camera.target.x += 0.1; }, true, false},
      {"field of view", [](S& s, L&) { s.camera.fov_y_degrees += 1; }, true, false},
      {"light position", [](S&, L& l) { l[0].position.x += 0.1; }, true, true},
      {"light attenuation", [](S&, L& l) { l[0].attenuation.y += 0.1f; }, true, true},
      {"light range", [](S&, L& l) { l[0].range += 5.0; }, true, true},
      {"light La", [](S&, L& l) { l[0].ambient += 0.1f; }, true, true},
      {"light Ld", [](S&, L& l) { l[0].diffuse += 0.1f; }, true, true},
      {"light Ls", [](S&, L& l) { l[0].specular += 0.1f; }, true, false},
      {"another light", [](S&, L& l) { l.push_back(l[0]); }, true, true},
      {"Ma", [](S& s, L&) { s.objects[first_sphere(s)].material.ambient += 0.1f; }, true, true},
      {"Md", [](S& s, L&) { s.objects[first_sphere(s)].material.diffuse += 0.1f; }, true, true},
      {"Ms", [](S& s, L&) { s.objects[first_sphere(s)].material.specular += 0.1f; }, true, false},
      {"shininess", [](S& s, L&) { s.objects[first_sphere(s)].material.shininess += 1; }, true, false},
      {"object origin", [](S& s, L&) { s.objects[first_sphere(s)].origin.x += 0.1; }, true, true},
      {"sphere radius", [](S& s, L&) { std::get<AnalyticSphere>(s.objects[first_sphere(s)].surface).radius *= 1.1; }, true, true},
      {"albedo scale", [](S& s, L&) { std::get<AnalyticRectangle>(s.objects[first_textured(s)].surface).albedo_scale *= 2.0; }, true,
       false},
      {"albedo texels",
       [](S& s, L&) {
         auto texture = std::make_shared<AlbedoTexture>(*s.albedo[0]);
         texture->srgb8[0] ^= 1;
         s.albedo[0] = texture;
       },
       true, false},
      // The room casts shadows, which the bake casts on the tessellation and the reference on the exact surfaces.
      {"a sphere's tessellation", [](S& s, L&) { s.objects[first_sphere(s)].mesh.positions[0].x += 1e-3f; }, false, true},
      {"a sphere's triangles",
       [](S& s, L&) { std::swap(s.objects[first_sphere(s)].mesh.indices[0], s.objects[first_sphere(s)].mesh.indices[1]); }, false, true},
      {"a sphere's chart coordinates", [](S& s, L&) { s.objects[first_sphere(s)].mesh.chart_uvs[0].x += 1e-3f; }, false, true},
      {"a mesh's positions", [](S& s, L&) { s.objects.back().mesh.positions[0].x += 1e-3f; }, true, true},
      {"a mesh's normals", [](S& s, L&) { s.objects.back().mesh.normals[0].y += 1e-3f; }, true, true},
  };
  return table;
}

TEST(CacheKeys, EachKeyChangesExactlyWithWhatItsResultReads) {
  const Scene scene = keyed_scene();
  ASSERT_TRUE(scene.shadows);
  ASSERT_FALSE(scene.albedo.empty());
  const std::vector<Light> lights = layout_lights(LightRig{}, 3, scene);
  const uint64_t reference = reference_key(scene, lights, 64, 36, 1), bake = bake_key(scene, lights, 16.0);
  EXPECT_EQ(reference_key(scene, lights, 64, 36, 1), reference) << "a key is a function of its inputs";
  for (const Input& in : inputs()) {
    Scene s = scene;
    std::vector<Light> l = lights;
    in.change(s, l);
    EXPECT_EQ(reference_key(s, l, 64, 36, 1) != reference, in.reference_reads) << in.name;
    EXPECT_EQ(bake_key(s, l, 16.0) != bake, in.bake_reads) << in.name;
  }
  // Each key's own settings.
  EXPECT_NE(reference_key(scene, lights, 64, 37, 1), reference);
  EXPECT_NE(reference_key(scene, lights, 64, 36, 2), reference);
  EXPECT_NE(bake_key(scene, lights, 8.0), bake);
}

}  // namespace
}  // namespace shadebench
