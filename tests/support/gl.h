#pragma once
// Helpers shared by the test suites: a real EGL context on llvmpipe (no mocks), a hand-built scene
// with known values, and running the shadebench binary as a user would.
#include <string>
#include <vector>

#include "harness/app/compare/comparison.h"
#include "harness/gl/context.h"
#include "harness/gl/render_target.h"
#include "scenes/scene.h"

namespace shadebench::test {

// The process-wide EGL context, made current (and glad reloaded) on every call.
GlContext& egl();

// A 2x2 quad at z = 0 facing +z (two triangles), camera at (0, 0, 5) looking at the origin, one
// point light at `light_position`; materials and light terms as tests/variants_test.cpp derives.
Scene quad_scene(glm::vec3 light_position, float shininess);
std::vector<Light> quad_lights(glm::vec3 light_position);

// Renders `variant` of `scene` into an RGBA32F target of size x size and returns the image.
ImageRgbaF render_variant(const std::string& variant, const Scene& scene, const std::vector<Light>& lights, int size);

struct CommandResult {
  int exit_status = -1;
  std::string out, err;
};
// Runs the built shadebench binary with `args` (a shell-quoted string), capturing stdout and stderr.
CommandResult run_shadebench(const std::string& args, const std::string& env = "");
std::string temp_dir(const std::string& name);  // a fresh, empty folder under the build's temp
std::string read_file(const std::string& path);

// The comparison of one case by its id; throws std::runtime_error when it was not compared.
const CaseComparison& case_in(const Comparison& c, const std::string& id);

}  // namespace shadebench::test
