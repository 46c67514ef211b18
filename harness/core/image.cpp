#include "harness/core/image.h"

#include <cmath>

namespace shadebench {

NonFiniteCount count_non_finite(const ImageRgbaF& image) {
  NonFiniteCount c;
  const size_t n = static_cast<size_t>(image.width) * image.height;
  for (size_t i = 0; i < n; ++i) {
    const float* p = &image.pixels[i * 4];
    const bool nan = std::isnan(p[0]) || std::isnan(p[1]) || std::isnan(p[2]);
    const bool inf = std::isinf(p[0]) || std::isinf(p[1]) || std::isinf(p[2]);
    c.nan_pixels += nan;
    c.inf_pixels += !nan && inf;
  }
  return c;
}

double coverage_of(const ImageIds& ids) {
  if (ids.ids.empty()) return 0.0;
  size_t covered = 0;
  for (int32_t id : ids.ids) covered += id != 0;
  return static_cast<double>(covered) / static_cast<double>(ids.ids.size());
}

float srgb_encode(float x) {
  if (!(x > 0.0f)) return 0.0f;
  if (x >= 1.0f) return 1.0f;
  return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

}  // namespace shadebench
