#pragma once
// A hand-built scene with known values, shared by the tests of the reference and of the variants.
#include <vector>

#include "scenes/scene.h"

namespace shadebench::test {

// A 2x2 quad at z = 0 facing +z (two triangles), camera at (0, 0, 5) looking at the origin; G = 0.1,
// Ma = 0.2, Md = 0.6, Ms = 0.5 and the given shininess (tests/gl/variants_test.cpp works out its pixels).
Scene quad_scene(float shininess);
// One point light at `position`: La = 0.3, Ld = 0.9, Ls = 0.6, k = (1, 0.5, 0.25).
std::vector<Light> quad_lights(glm::vec3 position);

// A fresh, empty folder under the system's temporary folder, unique to this test process.
std::string temp_dir(const std::string& name);
std::string read_file(const std::string& path);

}  // namespace shadebench::test
