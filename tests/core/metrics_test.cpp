// Image metrics: identities, closed forms, and agreement with independent implementations on the
// fixtures in tests/fixtures/metrics (numpy, scikit-image, NVlabs FLIP; their README says how).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>

#include "harness/core/image_io.h"
#include "harness/core/metrics/image_metrics.h"
#include "tests/support/scenes.h"

namespace shadebench {
namespace {

ImageRgbaF constant(int w, int h, float r, float g, float b) {
  ImageRgbaF img;
  img.width = w, img.height = h;
  img.pixels.resize(static_cast<size_t>(w) * h * 4);
  for (size_t i = 0; i < img.pixels.size(); i += 4) img.pixels[i] = r, img.pixels[i + 1] = g, img.pixels[i + 2] = b, img.pixels[i + 3] = 1;
  return img;
}

ImageRgbaF gradient(int w, int h) {
  ImageRgbaF img = constant(w, h, 0, 0, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* p = &img.pixels[(static_cast<size_t>(y) * w + x) * 4];
      p[0] = 0.2f + 0.6f * x / w, p[1] = 0.1f + 0.8f * y / h, p[2] = 0.5f;
    }
  return img;
}

// An approximation against its sibling, by hand on 4 pixels (all in the mask but the last): the
// reference 0.5; the sibling 0.5, 0.5, 0.6, 0.5; the approximation 0.5, 0.51 (differs by 0.01 > 1/255,
// error grew 0.01), 0.5 (differs by 0.1, but its error shrank from 0.1 to 0), 0.9 (not in the mask).
// Differ share 2/3, error-grew share 1/3; with no pixel in the mask, NaN.
TEST(Metrics, SiblingDifferenceCountsDifferingAndWorsenedPixels) {
  const ImageRgbaF ref = constant(4, 1, 0.5f, 0.5f, 0.5f);
  ImageRgbaF sib = ref, approx = ref;
  sib.pixels[2 * 4 + 1] = 0.6f;                                       // green of pixel 2
  approx.pixels[1 * 4 + 0] = 0.51f, approx.pixels[3 * 4 + 2] = 0.9f;  // red of pixel 1, blue of pixel 3
  const SiblingDifference d = sibling_difference(approx, sib, ref, {1, 1, 1, 0}, 1.0 / 255.0);
  EXPECT_DOUBLE_EQ(d.differ_share, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(d.error_grew_share, 1.0 / 3.0);
  EXPECT_TRUE(std::isnan(sibling_difference(approx, sib, ref, {0, 0, 0, 0}, 1.0 / 255.0).differ_share));
  EXPECT_THROW(sibling_difference(approx, constant(3, 1, 0, 0, 0), ref, {1, 1, 1, 0}, 0.01), std::invalid_argument);
}

TEST(Metrics, IdenticalImages) {
  ImageRgbaF a = gradient(64, 48);
  BasicError e = basic_error(a, a);
  EXPECT_EQ(e.rmse, 0.0);
  EXPECT_TRUE(std::isinf(e.psnr_db) && e.psnr_db > 0);
  EXPECT_DOUBLE_EQ(ssim_srgb_luma(a, a), 1.0);
  EXPECT_EQ(flip_ldr(a, a, kFlipDefaultPixelsPerDegree), 0.0);
}

TEST(Metrics, ConstantOffset) {
  const double delta = 0.0625;  // exact in float
  ImageRgbaF a = constant(40, 30, 0.25f, 0.5f, 0.125f), b = constant(40, 30, 0.3125f, 0.5625f, 0.1875f);
  BasicError e = basic_error(a, b);
  EXPECT_NEAR(e.rmse, delta, 1e-12);
  EXPECT_NEAR(e.mae, delta, 1e-12);
  EXPECT_NEAR(e.psnr_db, -20.0 * std::log10(delta), 1e-9);
}

TEST(Metrics, ClampsBeforeComparingAndCountsNonFinitePixels) {
  ImageRgbaF a = constant(8, 8, 0.5f, 0.5f, 0.5f), b = a;
  b.pixels[0] = NAN;
  b.pixels[4] = INFINITY;
  b.pixels[8] = 7.0f;  // clamps to 1
  NonFiniteCount nf = count_non_finite(b);
  EXPECT_EQ(nf.nan_pixels, 1u);
  EXPECT_EQ(nf.inf_pixels, 1u);
  BasicError e = basic_error(a, b);
  EXPECT_TRUE(std::isfinite(e.rmse));
  EXPECT_NEAR(e.max_abs_err, 0.5, 1e-12);
}

TEST(Metrics, DifferentSizesAreAnErrorNotANumber) {
  ImageRgbaF a = constant(16, 16, 0, 0, 0), b = constant(16, 15, 0, 0, 0);
  EXPECT_THROW(basic_error(a, b), std::invalid_argument);
  EXPECT_THROW(ssim_srgb_luma(a, b), std::invalid_argument);
  EXPECT_THROW(flip_ldr(a, b, 67.0), std::invalid_argument);
}

TEST(Metrics, InteriorMaskNeedsTheSameObjectAroundInBothMaps) {
  ImageIds a{5, 5, std::vector<int32_t>(25, 1)}, b = a;
  b.ids[0] = 2;  // corner differs: (1,1) loses its full neighbourhood
  auto m = interior_mask(a, b);
  EXPECT_EQ(m[1 * 5 + 1], 0);
  EXPECT_EQ(m[2 * 5 + 2], 1);
  EXPECT_EQ(m[0], 0);  // border pixels are never interior
  ImageIds bg{5, 5, std::vector<int32_t>(25, 0)};
  for (unsigned char v : interior_mask(bg, bg)) EXPECT_EQ(v, 0);  // background is excluded
}

TEST(Metrics, FlipUniformBlackAgainstWhiteIsColourTermOnly) {
  // docs/metrics.md: 0.967, independent of image size for a uniform difference.
  ImageRgbaF black = constant(32, 24, 0, 0, 0), white = constant(32, 24, 1, 1, 1);
  EXPECT_NEAR(flip_ldr(black, white, kFlipDefaultPixelsPerDegree), 0.9673252, 5e-4);
  EXPECT_NEAR(flip_ldr(constant(70, 50, 0, 0, 0), constant(70, 50, 1, 1, 1), kFlipDefaultPixelsPerDegree),
              flip_ldr(black, white, kFlipDefaultPixelsPerDegree), 1e-9);
}

TEST(Metrics, FlipGrowsMonotonicallyWithNoise) {
  ImageRgbaF ref = gradient(96, 64);
  double last = 0.0;
  for (float amplitude : {0.01f, 0.03f, 0.1f, 0.3f}) {
    std::mt19937 rng(7);
    std::normal_distribution<float> noise(0.0f, 1.0f);
    ImageRgbaF test = ref;
    for (size_t i = 0; i < test.pixels.size(); ++i)
      if (i % 4 != 3) test.pixels[i] += amplitude * noise(rng);
    double f = flip_ldr(ref, test, kFlipDefaultPixelsPerDegree);
    EXPECT_GT(f, last) << "amplitude " << amplitude;
    last = f;
  }
}

class FixtureTest : public ::testing::TestWithParam<std::string> {};

TEST_P(FixtureTest, AgreesWithIndependentImplementations) {
  const std::string dir = SHADEBENCH_FIXTURES_DIR "/metrics/";
  auto expected = nlohmann::json::parse(test::read_file(dir + "expected.json"))[GetParam()];
  ImageRgbaF ref = load_image_rgba(dir + GetParam() + ".ref.exr"), tst = load_image_rgba(dir + GetParam() + ".test.exr");
  ASSERT_EQ(ref.width, 96);
  ASSERT_EQ(ref.height, 64);
  BasicError e = basic_error(tst, ref);
  EXPECT_NEAR(e.rmse, expected["rmse"].get<double>(), 1e-6);
  EXPECT_NEAR(e.psnr_db, expected["psnr_db"].get<double>(), 1e-6 * std::max(1.0, std::abs(expected["psnr_db"].get<double>())));
  EXPECT_NEAR(ssim_srgb_luma(tst, ref), expected["ssim_srgb_luma"].get<double>(), 1e-6);
  EXPECT_NEAR(flip_ldr(ref, tst, expected["flip_ppd"].get<double>()), expected["flip_mean_ldr"].get<double>(),
              1e-4);  // as the fixture README allows: FLIP.h computes in float32
}

INSTANTIATE_TEST_SUITE_P(Fixtures, FixtureTest,
                         ::testing::Values("gradient-noise", "checker-blur", "sphere-posterized", "gray-0.5-vs-0.6", "black-vs-white"),
                         [](const auto& p) {
                           std::string s = p.param;
                           for (char& c : s) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return s;
                         });

}  // namespace
}  // namespace shadebench
