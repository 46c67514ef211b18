// Contexts create, clear to a known colour and read it back, on the headless backends (the window
// backend: tests/window/glfw_test.cpp).
#include <gtest/gtest.h>

#include "harness/gl/context.h"
#include "harness/gl/gl_info.h"
#include "harness/gl/render_target.h"
#include "tests/support/gl.h"

namespace shadebench {
namespace {

void expect_clear_reads_back() {
  RenderTarget target(17, 9, ColorFormat::Rgba32f, true);  // odd sizes catch row-order mistakes
  const float colour[4] = {0.25f, 0.5f, 0.75f, 1.0f};
  target.bind();
  target.clear(colour);
  glFinish();
  ImageRgbaF img = target.read_color();
  ImageIds ids = target.read_ids();
  ASSERT_EQ(img.width, 17);
  ASSERT_EQ(img.height, 9);
  for (size_t i = 0; i < img.pixels.size(); i += 4) {
    ASSERT_EQ(img.pixels[i + 0], 0.25f);
    ASSERT_EQ(img.pixels[i + 1], 0.5f);
    ASSERT_EQ(img.pixels[i + 2], 0.75f);
    ASSERT_EQ(img.pixels[i + 3], 1.0f);
  }
  for (int32_t id : ids.ids) ASSERT_EQ(id, 0);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(EglContext, ClearsToAKnownColourAndReadsItBack) {
  test::egl();
  EXPECT_EQ(test::egl().major_version() * 10 + test::egl().minor_version(), 45);  // what every shader needs
  expect_clear_reads_back();
}

TEST(EglContext, ReportsLimitsAndASoftwareRasteriserHere) {
  test::egl();
  GlInfo info = query_gl_info();
  EXPECT_FALSE(info.renderer.empty());
  EXPECT_GE(info.max_texture_size, 1024);
  EXPECT_GE(info.max_ubo_block_bytes, 65536);  // 1024 lights of 64 bytes
  EXPECT_GT(info.max_framebuffer_size(), 0);
}

TEST(OsMesaContext, ClearsToAKnownColourAndReadsItBack) {
  {
    auto context = create_context(Backend::OsMesa);
    EXPECT_EQ(context->backend(), Backend::OsMesa);
    EXPECT_EQ(context->major_version() * 10 + context->minor_version(), 45);
    expect_clear_reads_back();
  }
  test::egl();  // the shared context is current again for the tests that follow
}

TEST(RenderTarget, FlipsRowsOnceSoRowZeroIsTheTop) {
  test::egl();
  RenderTarget target(4, 4, ColorFormat::Rgba32f, false);
  const float black[4] = {0, 0, 0, 1};
  target.bind();
  target.clear(black);
  // Paint GL's bottom row (y = 0 in GL) white with a scissored clear.
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 4, 1);
  const float white[4] = {1, 1, 1, 1};
  glClearBufferfv(GL_COLOR, 0, white);
  glDisable(GL_SCISSOR_TEST);
  glFinish();
  ImageRgbaF img = target.read_color();
  EXPECT_EQ(img.pixels[(3 * 4 + 0) * 4], 1.0f);  // last saved row = GL's bottom row
  EXPECT_EQ(img.pixels[0], 0.0f);                // first saved row = the top
}

}  // namespace
}  // namespace shadebench
