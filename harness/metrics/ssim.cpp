// SSIM, Wang, Bovik, Sheikh, Simoncelli, "Image quality assessment: from error visibility to structural
// similarity", IEEE TIP 13(4), 2004, on the luma of the sRGB-encoded images (metrics.md).
#include <cmath>
#include <stdexcept>
#include <thread>
#include <vector>

#include "harness/metrics/image_metrics.h"
#include "harness/output/images.h"

namespace shadebench {
namespace {
constexpr double kK1 = 0.01, kK2 = 0.03;  // Wang et al. 2004, section III-C
constexpr double kC1 = (kK1 * 1.0) * (kK1 * 1.0), kC2 = (kK2 * 1.0) * (kK2 * 1.0);  // dynamic range L = 1
constexpr int kRadius = 5;                 // 11x11 window
constexpr double kSigma = 1.5;             // circular-symmetric Gaussian, sigma 1.5 samples

// Rec. 709 luma weights on the sRGB-encoded channels (metrics.md).
std::vector<double> srgb_luma(const ImageRgbaF& img) {
  std::vector<double> y(static_cast<size_t>(img.width) * img.height);
  for (size_t i = 0; i < y.size(); ++i)
    y[i] = 0.2126 * srgb_encode(img.pixels[i * 4]) + 0.7152 * srgb_encode(img.pixels[i * 4 + 1]) +
           0.0722 * srgb_encode(img.pixels[i * 4 + 2]);
  return y;
}

template <class F>
void parallel_rows(int rows, F f) {
  unsigned n = std::max(1u, std::min(std::thread::hardware_concurrency(), 8u));
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < n; ++t)
    pool.emplace_back([&, t] {
      for (int r = static_cast<int>(t); r < rows; r += static_cast<int>(n)) f(r);
    });
  for (auto& th : pool) th.join();
}
}  // namespace

double ssim_srgb_luma(const ImageRgbaF& a, const ImageRgbaF& b) {
  if (a.width != b.width || a.height != b.height) throw std::invalid_argument("SSIM: image sizes differ");
  const int w = a.width, h = a.height;
  if (w < 2 * kRadius + 1 || h < 2 * kRadius + 1) throw std::invalid_argument("SSIM: image smaller than the 11x11 window");
  double weights[2 * kRadius + 1], sum = 0.0;
  for (int k = -kRadius; k <= kRadius; ++k) sum += weights[k + kRadius] = std::exp(-(k * k) / (2.0 * kSigma * kSigma));
  for (double& wgt : weights) wgt /= sum;

  const std::vector<double> x = srgb_luma(a), y = srgb_luma(b);
  // Horizontal pass over the valid columns for x, y, x^2, y^2, xy, then vertical over the valid rows.
  const int vw = w - 2 * kRadius, vh = h - 2 * kRadius;
  std::vector<double> hx(static_cast<size_t>(vw) * h * 5);
  parallel_rows(h, [&](int r) {
    const double* xr = &x[static_cast<size_t>(r) * w];
    const double* yr = &y[static_cast<size_t>(r) * w];
    for (int c = 0; c < vw; ++c) {
      double s[5] = {0, 0, 0, 0, 0};
      for (int k = 0; k <= 2 * kRadius; ++k) {
        double xv = xr[c + k], yv = yr[c + k], wk = weights[k];
        s[0] += wk * xv, s[1] += wk * yv, s[2] += wk * xv * xv, s[3] += wk * yv * yv, s[4] += wk * xv * yv;
      }
      for (int q = 0; q < 5; ++q) hx[(static_cast<size_t>(q) * h + r) * vw + c] = s[q];
    }
  });
  std::vector<double> row_sums(vh, 0.0);
  parallel_rows(vh, [&](int r) {
    double acc = 0.0;
    for (int c = 0; c < vw; ++c) {
      double s[5] = {0, 0, 0, 0, 0};
      for (int k = 0; k <= 2 * kRadius; ++k)
        for (int q = 0; q < 5; ++q) s[q] += weights[k] * hx[(static_cast<size_t>(q) * h + r + k) * vw + c];
      double mx = s[0], my = s[1];
      double vx = s[2] - mx * mx, vy = s[3] - my * my, cxy = s[4] - mx * my;  // population (1/N) weighting
      acc += ((2 * mx * my + kC1) * (2 * cxy + kC2)) / ((mx * mx + my * my + kC1) * (vx + vy + kC2));
    }
    row_sums[r] = acc;
  });
  double total = 0.0;
  for (double v : row_sums) total += v;
  return total / (static_cast<double>(vw) * vh);  // mean over the windows inside the image
}

}  // namespace shadebench
