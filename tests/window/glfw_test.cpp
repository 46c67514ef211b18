// The GLFW window backend: it needs an X display, so CTest runs these under xvfb-run -a. Without a
// display they fail, never skip.
#include <gtest/gtest.h>

#include "harness/gl/context.h"
#include "harness/gl/render_target.h"
#include "tests/support/process.h"

namespace shadebench {
namespace {

TEST(GlfwContext, ClearsToAKnownColourAndReadsItBack) {
  std::unique_ptr<GlContext> context;
  try {
    context = create_context(Backend::Glfw);
  } catch (const ContextError& e) {
    FAIL() << "no GLFW context (run under xvfb-run -a): " << e.what();
  }
  EXPECT_EQ(context->backend(), Backend::Glfw);
  EXPECT_EQ(context->major_version() * 10 + context->minor_version(), 45);
  RenderTarget target(17, 9, ColorFormat::Rgba32f, true);
  const float colour[4] = {0.25f, 0.5f, 0.75f, 1.0f};
  target.bind();
  target.clear(colour);
  glFinish();
  const ImageRgbaF img = target.read_color();
  for (size_t i = 0; i < img.pixels.size(); i += 4) ASSERT_EQ(img.pixels[i + 1], 0.5f);
}

TEST(GlfwContext, RunsTheSweepInAWindowContext) {
  const std::string out = test::temp_dir("glfw") + "/run";
  auto r = test::run_shadebench(
      "run --backend glfw --triangles 1e3 --lights 1 --size 64x36 --variants pixel --frames 2 "
      "--min-time 0 --rounds 1 --quiet --ref-cache none --out " +
      out);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(test::read_file(out + "/results.csv").find(",glfw,"), std::string::npos);
}

}  // namespace
}  // namespace shadebench
