// RMSE, PSNR, MAE, max error, the interior mask and the comparison that combines every metric.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "harness/core/image.h"
#include "harness/core/metrics/image_metrics.h"

namespace shadebench {
namespace {
float clamp01(float x) { return std::isnan(x) ? 0.0f : std::min(1.0f, std::max(0.0f, x)); }

void require_same_size(const ImageRgbaF& a, const ImageRgbaF& b) {
  if (a.width != b.width || a.height != b.height || a.pixels.size() != b.pixels.size())
    throw std::invalid_argument("image sizes differ: " + std::to_string(a.width) + "x" + std::to_string(a.height) + " against " +
                                std::to_string(b.width) + "x" + std::to_string(b.height));
}
}  // namespace

double psnr_from_rmse(double rmse) { return rmse > 0.0 ? -20.0 * std::log10(rmse) : std::numeric_limits<double>::infinity(); }

BasicError basic_error(const ImageRgbaF& a, const ImageRgbaF& b, const std::vector<unsigned char>* mask) {
  require_same_size(a, b);
  BasicError e;
  double sq = 0.0, abs_sum = 0.0;
  size_t n = 0;
  const size_t pixels = static_cast<size_t>(a.width) * a.height;
  for (size_t i = 0; i < pixels; ++i) {
    if (mask && !(*mask)[i]) continue;
    for (int c = 0; c < 3; ++c) {
      double d = static_cast<double>(clamp01(a.pixels[i * 4 + c])) - clamp01(b.pixels[i * 4 + c]);
      sq += d * d;
      abs_sum += std::abs(d);
      if (std::abs(d) > e.max_abs_err) {
        e.max_abs_err = std::abs(d);
        e.max_x = static_cast<int>(i % a.width);
        e.max_y = static_cast<int>(i / a.width);
      }
    }
    n += 3;
  }
  if (n == 0) {
    e.rmse = e.mae = e.psnr_db = std::numeric_limits<double>::quiet_NaN();
    return e;
  }
  e.rmse = std::sqrt(sq / static_cast<double>(n));
  e.mae = abs_sum / static_cast<double>(n);
  e.psnr_db = psnr_from_rmse(e.rmse);
  return e;
}

SiblingDifference sibling_difference(const ImageRgbaF& a, const ImageRgbaF& s, const ImageRgbaF& r, const std::vector<unsigned char>& mask,
                                     double threshold) {
  if (a.width != s.width || a.height != s.height || a.width != r.width || a.height != r.height ||
      mask.size() != static_cast<size_t>(a.width) * a.height)
    throw std::invalid_argument("image sizes differ");
  size_t n = 0, differ = 0, grew = 0;
  for (size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i]) continue;
    ++n;
    double d = 0, ea = 0, es = 0;
    for (int c = 0; c < 3; ++c) {
      const double va = clamp01(a.pixels[i * 4 + c]), vs = clamp01(s.pixels[i * 4 + c]), vr = clamp01(r.pixels[i * 4 + c]);
      d = std::max(d, std::abs(va - vs)), ea = std::max(ea, std::abs(va - vr)), es = std::max(es, std::abs(vs - vr));
    }
    differ += d > threshold, grew += ea - es > threshold;
  }
  if (!n) return {NAN, NAN};
  return {static_cast<double>(differ) / static_cast<double>(n), static_cast<double>(grew) / static_cast<double>(n)};
}

std::vector<unsigned char> interior_mask(const ImageIds& a, const ImageIds& b) {
  if (a.width != b.width || a.height != b.height) throw std::invalid_argument("object-id map sizes differ");
  const int w = a.width, h = a.height;
  std::vector<unsigned char> mask(static_cast<size_t>(w) * h, 0);
  for (int y = 1; y + 1 < h; ++y)
    for (int x = 1; x + 1 < w; ++x) {
      const int32_t id = a.ids[static_cast<size_t>(y) * w + x];
      if (id == 0) continue;
      bool same = true;
      for (int dy = -1; dy <= 1 && same; ++dy)
        for (int dx = -1; dx <= 1 && same; ++dx) {
          size_t k = static_cast<size_t>(y + dy) * w + (x + dx);
          same = a.ids[k] == id && b.ids[k] == id;
        }
      mask[static_cast<size_t>(y) * w + x] = same;
    }
  return mask;
}

ErrorMetrics compare_images(const ImageRgbaF& render, const ImageIds& render_ids, const ImageRgbaF& reference,
                            const ImageIds& reference_ids) {
  require_same_size(render, reference);
  ErrorMetrics m;
  BasicError all = basic_error(render, reference);
  m.rmse = all.rmse;
  m.psnr_db = all.psnr_db;
  m.mae = all.mae;
  m.max_abs_err = all.max_abs_err;
  m.max_abs_err_x = all.max_x;
  m.max_abs_err_y = all.max_y;
  m.ssim = ssim_srgb_luma(render, reference);
  m.flip_mean = flip_ldr(reference, render, kFlipDefaultPixelsPerDegree);
  std::vector<unsigned char> mask = interior_mask(render_ids, reference_ids);
  for (unsigned char v : mask) m.interior_pixels += v;
  BasicError interior = basic_error(render, reference, &mask);
  m.interior_rmse = interior.rmse;
  m.interior_psnr_db = interior.psnr_db;
  for (size_t i = 0; i < render_ids.ids.size(); ++i) m.coverage_mismatch_pixels += render_ids.ids[i] != reference_ids.ids[i];
  return m;
}

}  // namespace shadebench
