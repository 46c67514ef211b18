#pragma once
// A real EGL context on llvmpipe (no mocks), and a variant rendered into an RGBA32F target.
#include <string>
#include <vector>

#include "harness/gl/context.h"
#include "harness/gl/gpu_scene.h"
#include "harness/gl/render_target.h"
#include "tests/support/scenes.h"

namespace shadebench::test {

GlContext& egl();  // the process's EGL context, made current (and glad reloaded) on every call
// `variant` of `scene` under `lights`, drawn into a size x size RGBA32F target.
// Through the light and material buffers (uniform, the default) or with their values folded (constant).
ImageRgbaF render_variant(const std::string& variant, const Scene& scene, const std::vector<Light>& lights, int size,
                          Specialization specialization = Specialization::Uniform);

}  // namespace shadebench::test
