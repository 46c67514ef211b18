#pragma once
// Saving a case's scored frame: PNG for eyes (sRGB-encoded, clamped), EXR for numbers (linear floats),
// and the object ids as a one-channel EXR. Also the NaN/Inf census that must precede any clamping.
#include <string>

#include "harness/gl/render_target.h"

namespace shadebench {

struct NonFiniteCount {
  size_t nan_pixels = 0, inf_pixels = 0;  // pixels with any NaN (resp. any Inf and no NaN) in R, G, B
};
NonFiniteCount count_non_finite(const ImageRgbaF& image);

float srgb_encode(float linear);  // IEC 61966-2-1 transfer function, input clamped to [0, 1]

// Throw std::runtime_error naming the file.
void save_png_srgb(const ImageRgbaF& image, const std::string& path);
void save_exr(const ImageRgbaF& image, const std::string& path);
void save_ids_exr(const ImageIds& ids, const std::string& path);
ImageRgbaF load_exr_rgba(const std::string& path);  // missing channels: G, B = R, A = 1

}  // namespace shadebench
