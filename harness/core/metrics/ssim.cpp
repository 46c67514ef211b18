// SSIM, Wang, Bovik, Sheikh, Simoncelli, "Image quality assessment: from error visibility to structural
// similarity", IEEE TIP 13(4), 2004, on the luma of the sRGB-encoded images (docs/metrics.md).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>
#include <vector>

#include "harness/core/cpu_affinity.h"
#include "harness/core/image.h"
#include "harness/core/metrics/image_metrics.h"
#include "harness/core/parallel.h"

namespace shadebench {
namespace {
constexpr double kK1 = 0.01, kK2 = 0.03;                                            // Wang et al. 2004, section III-C
constexpr double kC1 = (kK1 * 1.0) * (kK1 * 1.0), kC2 = (kK2 * 1.0) * (kK2 * 1.0);  // dynamic range L = 1
constexpr int kRadius = 5;                                                          // 11x11 window
constexpr double kSigma = 1.5;                                                      // circular-symmetric Gaussian, sigma 1.5 samples

// Rec. 709 luma weights on the sRGB-encoded channels (docs/metrics.md).

// Rec. 709 luma weights on the sRGB-encoded channels (docs/metrics.md).
std::vector<double> srgb_luma(const ImageRgbaF& img) {
  std::vector<double> y(static_cast<size_t>(img.width) * img.height);
  parallel_rows(img.height, [&](int r) {
    for (size_t i = static_cast<size_t>(r) * img.width; i < static_cast<size_t>(r + 1) * img.width; ++i)
      y[i] = 0.2126 * srgb_encode(img.pixels[i * 4]) + 0.7152 * srgb_encode(img.pixels[i * 4 + 1]) +
             0.0722 * srgb_encode(img.pixels[i * 4 + 2]);
  });
  return y;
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
  // Windowed moments of x, y, x^2, y^2, xy: a horizontal pass over the valid columns, then a vertical
  // pass over the valid rows. Each thread takes a band of output rows and keeps the horizontal moments
  // of the last 11 input rows in a ring (in cache); loops run along rows so that they vectorise.
  const int vw = w - 2 * kRadius, vh = h - 2 * kRadius;
  constexpr int kTaps = 2 * kRadius + 1;
  std::vector<double> row_sums(vh, 0.0);
  const unsigned threads = std::min(worker_count(), 8u);
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      const int r0 = static_cast<int>(static_cast<long>(vh) * t / threads),
                r1 = static_cast<int>(static_cast<long>(vh) * (t + 1) / threads);
      std::vector<double> ring(static_cast<size_t>(kTaps) * 5 * vw), s(static_cast<size_t>(5) * vw);
      auto horizontal = [&](int r) {  // moments of input row r into its ring slot
        double* out = &ring[static_cast<size_t>(r % kTaps) * 5 * vw];
        std::fill(out, out + 5 * vw, 0.0);
        const double* xr = &x[static_cast<size_t>(r) * w];
        const double* yr = &y[static_cast<size_t>(r) * w];
        for (int k = 0; k < kTaps; ++k) {
          const double wk = weights[k];
          const double* xs = xr + k;
          const double* ys = yr + k;
          for (int c = 0; c < vw; ++c) {
            out[c] += wk * xs[c];
            out[vw + c] += wk * ys[c];
            out[2 * vw + c] += wk * xs[c] * xs[c];
            out[3 * vw + c] += wk * ys[c] * ys[c];
            out[4 * vw + c] += wk * xs[c] * ys[c];
          }
        }
      };
      if (r0 < r1)
        for (int k = 0; k < kTaps - 1; ++k) horizontal(r0 + k);
      for (int r = r0; r < r1; ++r) {
        horizontal(r + kTaps - 1);
        std::fill(s.begin(), s.end(), 0.0);
        for (int k = 0; k < kTaps; ++k) {
          const double* src = &ring[static_cast<size_t>((r + k) % kTaps) * 5 * vw];
          const double wk = weights[k];
          for (int c = 0; c < 5 * vw; ++c) s[c] += wk * src[c];
        }
        double acc = 0.0;
        for (int c = 0; c < vw; ++c) {
          double mx = s[c], my = s[vw + c];
          double vx = s[2 * vw + c] - mx * mx, vy = s[3 * vw + c] - my * my, cxy = s[4 * vw + c] - mx * my;  // 1/N
          acc += ((2 * mx * my + kC1) * (2 * cxy + kC2)) / ((mx * mx + my * my + kC1) * (vx + vy + kC2));
        }
        row_sums[r] = acc;
      }
    });
  for (auto& th : pool) th.join();
  double total = 0.0;
  for (double v : row_sums) total += v;
  return total / (static_cast<double>(vw) * vh);  // mean over the windows inside the image
}

}  // namespace shadebench
