// A scene file's explicit light list (lights.list), through the loader, the generator and the GL
// pipeline, renders pixels worked out by hand: the lights are used as given (no 1/N, no size scaling).
//
// An OBJ 2x2 quad at z = 0 facing +z, camera at (0, 0, 5) looking at the origin, 65x65 pixels so that
// pixel (32, 32) sees P = (0, 0, 0), N = (0, 0, 1). Md = 0.8, Ma = Ms = 0, G = 0. Two lights:
//   point at (0, 0, 2), k = (1, 0, 0.25), Ld = (1, 0.5, 0.25): d = 2, att = 1 / (1 + 0.25 * 4) = 0.5, N.L = 1
//   directional towards (0, 0, 1), Ld = 0.2: N.L = 1
// pixel:  Md (att Ld + 0.2) = 0.8 * (0.5, 0.25, 0.125) + 0.16 = (0.56, 0.36, 0.26)
// simple: the corners' colour (all alike by symmetry), at (1, 1, 0): d = sqrt 6, att = 1 / (1 + 1.5) = 0.4,
//   N.L = 2 / sqrt 6 = 0.81649658: 0.8 * 0.4 * 0.81649658 * Ld + 0.16 = (0.42127891, 0.29063946, 0.22531973)
#include <gtest/gtest.h>

#include <fstream>

#include "scenes/generators.h"
#include "scenes/scene_spec.h"
#include "tests/support/gl.h"

namespace shadebench {
namespace {

constexpr int kSize = 65;

TEST(ExplicitLights, ASceneFilesListRendersTheHandWorkedPixel) {
  const std::string dir = test::temp_dir("explicit-lights");
  std::ofstream(dir + "/quad.obj") << "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf 1//1 3//1 4//1\n";
  std::ofstream(dir + "/quad.json") << R"({
    "generator": "mesh", "global_ambient": 0,
    "params": {"file": "quad.obj", "material": {"ambient": 0, "diffuse": 0.8, "specular": 0}},
    "camera": {"position": [0, 0, 5], "target": [0, 0, 0], "fov_y": 45, "near": 1, "far": 10},
    "lights": {"list": [
      {"type": "point", "position": [0, 0, 2], "attenuation": [1, 0, 0.25], "diffuse": [1, 0.5, 0.25], "specular": 0},
      {"type": "directional", "direction": [0, 0, 1], "diffuse": 0.2, "specular": 0}]}})";
  const SceneSpec spec = load_scene_spec(dir + "/quad.json");
  const Scene scene = build_scene(spec, 0);
  const std::vector<Light> lights = scene_lights(spec, 1, scene);
  ASSERT_EQ(lights.size(), 2u);
  const struct {
    const char* variant;
    glm::dvec3 expected;
  } cases[] = {{"pixel", {0.56, 0.36, 0.26}}, {"simple", {0.42127891, 0.29063946, 0.22531973}}};
  for (const auto& c : cases) {
    const ImageRgbaF img = test::render_variant(c.variant, scene, lights, kSize);
    for (int ch = 0; ch < 3; ++ch)
      EXPECT_NEAR(img.pixels[((32 * kSize) + 32) * 4 + ch], c.expected[ch], 2e-6) << c.variant << " channel " << ch;
  }
}

}  // namespace
}  // namespace shadebench
