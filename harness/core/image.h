#pragma once
// Images as the harness holds them: linear RGBA floats and object ids, row 0 at the top (GL's bottom-up
// rows are flipped once, at read-back).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace shadebench {

struct Size {
  int width = 0, height = 0;
  bool operator==(const Size& o) const { return width == o.width && height == o.height; }
  bool operator<(const Size& o) const { return width != o.width ? width < o.width : height < o.height; }
};

struct ImageRgbaF {  // linear RGBA, width * height * 4 floats
  int width = 0, height = 0;
  std::vector<float> pixels;
};
struct ImageIds {  // object index + 1 per pixel, 0 = background
  int width = 0, height = 0;
  std::vector<int32_t> ids;
};

// Pixels with a NaN in R, G or B, and pixels with an Inf (and no NaN): counted before anything clamps.
struct NonFiniteCount {
  size_t nan_pixels = 0, inf_pixels = 0;
};
NonFiniteCount count_non_finite(const ImageRgbaF& image);

double coverage_of(const ImageIds& ids);  // share of pixels that show an object

float srgb_encode(float linear);  // IEC 61966-2-1, input clamped to [0, 1], NaN to 0

}  // namespace shadebench
