// Cross-checks against OpenImageIO itself, linked directly here (the harness loads it only as a
// module): RMSE and PSNR against ImageBufAlgo::compare on the fixtures, and the files our writers make
// read back by OpenImageIO with the values written.
#include <gtest/gtest.h>

#include <cmath>

#include <OpenImageIO/imagebufalgo.h>

#include "harness/core/image_io.h"
#include "harness/core/metrics/image_metrics.h"
#include "tests/support/scenes.h"

namespace shadebench {
namespace {

class OiioFixture : public ::testing::TestWithParam<std::string> {};

TEST_P(OiioFixture, RmseAndPsnrAgreeWithImageBufAlgoCompare) {
  const std::string dir = SHADEBENCH_FIXTURES_DIR "/metrics/";
  const ImageRgbaF ref = load_image_rgba(dir + GetParam() + ".ref.exr"), tst = load_image_rgba(dir + GetParam() + ".test.exr");
  const BasicError e = basic_error(tst, ref);
  // Over R, G, B (our values are clamped to [0, 1]; the fixtures already are).
  OIIO::ImageBuf a(dir + GetParam() + ".test.exr"), b(dir + GetParam() + ".ref.exr");
  const auto cr = OIIO::ImageBufAlgo::compare(a, b, 1.0f, 1.0f, OIIO::ROI(0, 96, 0, 64, 0, 1, 0, 3));
  EXPECT_NEAR(e.rmse, cr.rms_error, 1e-6);
  if (std::isfinite(cr.PSNR) && cr.rms_error > 0) {
    EXPECT_NEAR(e.psnr_db, cr.PSNR, 1e-4);
  }
}

INSTANTIATE_TEST_SUITE_P(Fixtures, OiioFixture,
                         ::testing::Values("gradient-noise", "checker-blur", "sphere-posterized", "gray-0.5-vs-0.6", "black-vs-white"),
                         [](const auto& p) {
                           std::string s = p.param;
                           for (char& c : s) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return s;
                         });

TEST(ImageIo, WhatTheModuleWritesOpenImageIoReadsBack) {
  const std::string dir = test::temp_dir("imageio");
  ImageRgbaF img;
  img.width = 3, img.height = 2;
  img.pixels = {0, 0.25f, 0.5f, 1, 1, 2, -1, 1, 0.1f, 0.2f, 0.3f, 1, 0.5f, 0.5f, 0.5f, 1, 0.75f, 0, 1, 1, 1e-3f, 1e3f, 0, 1};
  save_exr(img, dir + "/a.exr");
  save_png_srgb(img, dir + "/a.png");
  OIIO::ImageBuf exr(dir + "/a.exr"), png(dir + "/a.png");
  ASSERT_TRUE(exr.read() && png.read());
  float px[4];
  exr.getpixel(1, 0, px, 4);  // row 0 is the file's first row
  EXPECT_EQ(px[0], 1.0f);
  EXPECT_EQ(px[1], 2.0f);  // linear floats, unclamped
  EXPECT_EQ(px[2], -1.0f);
  png.getpixel(0, 0, px, 3);
  EXPECT_NEAR(px[1], 137.0f / 255.0f, 1e-6);  // sRGB(0.25) = 0.5371 -> 137
  png.getpixel(1, 0, px, 3);
  EXPECT_EQ(px[0], 1.0f);  // clamped
  EXPECT_EQ(px[2], 0.0f);
}

}  // namespace
}  // namespace shadebench
