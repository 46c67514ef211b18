#include "harness/core/heatmap.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "harness/core/image_io.h"

namespace shadebench {
namespace {
// Viridis (van der Walt and Smith, matplotlib 2015) as a degree-6 polynomial fit in sRGB, by Matt Zucker
// (shadertoy WlfXRN, CC0); maximum deviation from the table about 1/255.
void viridis(float t, unsigned char out[3]) {
  static const double c[7][3] = {
      {0.2777273272234177, 0.005407344544966578, 0.3340998053353061}, {0.1050930431085774, 1.404613529898575, 1.384590162594685},
      {-0.3308618287255563, 0.214847559468213, 0.09509516302823659},  {-4.634230498983486, -5.799100973351585, -19.33244095627987},
      {6.228269936347081, 14.17993336680509, 56.69055260068105},      {4.776384997670288, -13.74514537774601, -65.35303263337234},
      {-5.435455855934631, 4.645852612178535, 26.3124352495832}};
  for (int k = 0; k < 3; ++k) {
    double v = c[6][k];
    for (int p = 5; p >= 0; --p) v = c[p][k] + t * v;
    out[k] = static_cast<unsigned char>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
  }
}
float clamp01(float x) { return std::isnan(x) ? 0.0f : std::clamp(x, 0.0f, 1.0f); }
}  // namespace

void save_error_heatmap(const ImageRgbaF& render, const ImageRgbaF& reference, const std::string& path) {
  if (render.width != reference.width || render.height != reference.height) throw std::invalid_argument("heatmap: image sizes differ");
  const size_t n = static_cast<size_t>(render.width) * render.height;
  std::vector<unsigned char> rgb(n * 3);
  for (size_t i = 0; i < n; ++i) {
    float e = 0.0f;
    for (int c = 0; c < 3; ++c) e = std::max(e, std::abs(clamp01(render.pixels[i * 4 + c]) - clamp01(reference.pixels[i * 4 + c])));
    viridis(std::min(e / kHeatmapRange, 1.0f), &rgb[i * 3]);
  }
  save_png_rgb8(render.width, render.height, rgb, "max |render - reference| over R,G,B, viridis from 0 to 0.1 (linear values)", path);
}

}  // namespace shadebench
