// Cross-checks against OpenImageIO itself, linked directly here (the harness loads it only as a
// module): RMSE and PSNR against ImageBufAlgo::compare on the fixtures, and the files our writers make
// read back by OpenImageIO with the values written.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include <OpenImageIO/imagebufalgo.h>
#include <png.h>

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

// A PNG of any 8-bit or lower layout, written with libpng itself (C calls only: no C++ object lives in
// the frame that calls setjmp).
bool write_png(const char* path, int w, int h, int color_type, int bit_depth, int interlace, const unsigned char* rows, size_t stride,
               const png_color* palette, int colors, const unsigned char* alpha_of_palette, int alphas) {
  FILE* f = std::fopen(path, "wb");
  if (!f) return false;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    return false;
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, w, h, bit_depth, color_type, interlace, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (palette) png_set_PLTE(png, info, palette, colors);
  if (alpha_of_palette) png_set_tRNS(png, info, alpha_of_palette, alphas, nullptr);
  png_write_info(png, info);
  const int passes = png_set_interlace_handling(png);
  for (int pass = 0; pass < passes; ++pass)
    for (int y = 0; y < h; ++y) png_write_row(png, rows + static_cast<size_t>(y) * stride);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
  return true;
}

// The PNG reader (libpng, harness/core/image_io.cpp) gives every 8-bit layout as OpenImageIO reads it
// with its alpha left unassociated (the colours as stored): gray as R = G = B, its alpha as A, a palette
// (also 4-bit) expanded with its transparency, an interlaced file as a plain one.
TEST(ImageIo, EveryEightBitPngLayoutReadsAsOpenImageIoReadsIt) {
  const std::string dir = test::temp_dir("pnglayouts");
  const int w = 7, h = 5;
  std::vector<unsigned char> gray(w * h), ga(w * h * 2), rgb(w * h * 3), rgba(w * h * 4), index(w * h), nibbles(4 * h, 0);
  for (int i = 0; i < w * h; ++i) {
    gray[i] = static_cast<unsigned char>(i * 7), ga[2 * i] = static_cast<unsigned char>(i * 5),
    ga[2 * i + 1] = static_cast<unsigned char>(255 - i);
    for (int c = 0; c < 3; ++c) rgb[3 * i + c] = static_cast<unsigned char>(i * 3 + c * 60);
    for (int c = 0; c < 4; ++c) rgba[4 * i + c] = static_cast<unsigned char>(i * 6 + c * 50);
    index[i] = static_cast<unsigned char>(i % 3);
    nibbles[(i / w) * 4 + (i % w) / 2] |= static_cast<unsigned char>((i % 3) << ((i % 2) ? 0 : 4));
  }
  const png_color palette[3] = {{10, 20, 30}, {200, 100, 50}, {0, 255, 128}};
  const unsigned char transparency[2] = {255, 64};
  struct Layout {
    const char* name;
    int color_type, bit_depth, interlace;
    const unsigned char* rows;
    size_t stride;
    bool palette;
  };
  const Layout layouts[] = {
      {"gray", PNG_COLOR_TYPE_GRAY, 8, PNG_INTERLACE_NONE, gray.data(), size_t(w), false},
      {"gray-alpha", PNG_COLOR_TYPE_GRAY_ALPHA, 8, PNG_INTERLACE_NONE, ga.data(), size_t(w) * 2, false},
      {"palette-trns", PNG_COLOR_TYPE_PALETTE, 8, PNG_INTERLACE_NONE, index.data(), size_t(w), true},
      {"palette-4bit", PNG_COLOR_TYPE_PALETTE, 4, PNG_INTERLACE_NONE, nibbles.data(), 4, true},
      {"rgb-interlaced", PNG_COLOR_TYPE_RGB, 8, PNG_INTERLACE_ADAM7, rgb.data(), size_t(w) * 3, false},
      {"rgba", PNG_COLOR_TYPE_RGBA, 8, PNG_INTERLACE_NONE, rgba.data(), size_t(w) * 4, false},
  };
  for (const Layout& l : layouts) {
    const std::string path = dir + "/" + l.name + ".png";
    ASSERT_TRUE(write_png(path.c_str(), w, h, l.color_type, l.bit_depth, l.interlace, l.rows, l.stride, l.palette ? palette : nullptr, 3,
                          l.palette ? transparency : nullptr, 2))
        << l.name;
    const ImageRgbaF ours = load_image_rgba(path);
    OIIO::ImageSpec as_stored;  // colours as the file holds them: OpenImageIO would multiply alpha in
    as_stored.attribute("oiio:UnassociatedAlpha", 1);
    OIIO::ImageBuf theirs(path, 0, 0, nullptr, &as_stored);
    ASSERT_TRUE(theirs.read()) << l.name;
    const int channels = theirs.spec().nchannels, alpha = theirs.spec().alpha_channel;
    ASSERT_EQ(ours.width, w) << l.name;
    ASSERT_EQ(ours.height, h) << l.name;
    EXPECT_EQ(read_image_specification(path).channels, channels) << l.name;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        float px[4];
        theirs.getpixel(x, y, px, 4);
        const int colours = alpha >= 0 ? channels - 1 : channels;
        for (int c = 0; c < 3; ++c)  // OpenImageIO scales by 1/255 where ours divides by 255: within an ULP or two
          EXPECT_FLOAT_EQ(ours.pixels[(y * w + x) * 4 + c], px[colours == 1 ? 0 : c]) << l.name << " " << x << "," << y;
        EXPECT_FLOAT_EQ(ours.pixels[(y * w + x) * 4 + 3], alpha >= 0 ? px[alpha] : 1.0f) << l.name << " " << x << "," << y;
      }
  }
}

}  // namespace
}  // namespace shadebench
