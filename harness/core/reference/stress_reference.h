#pragma once
// What the stress suite scores a variant against (docs/robustness.md, Numerical stability): the
// variant's own model in double precision at the pixel centres, the same formula evaluated in float32
// at the same hit points (camera-relative, as the GPU sees them), and a per-pixel allowance for what a
// GPU may do beyond float32 arithmetic: the GLSL 4.50 precision table's built-ins (pow, inversesqrt,
// division), the interpolation of varyings, and the rasteriser's sub-pixel snapping of positions.
#include <vector>

#include "harness/core/image.h"
#include "harness/core/reference/reference_renderer.h"

namespace shadebench {

struct PrecisionModel {
  int subpixel_bits = 4;    // GL_SUBPIXEL_BITS of the context (GL requires at least 4)
  double varying_ulps = 4;  // interpolated varyings: within this many ULPs of their magnitude (GL states no bound)
  // Where the rasteriser may sample a pixel: Float, within varying_ulps ULPs of its window coordinates
  // (interpolation evaluated in float, as llvmpipe does); Snapped, within half a sub-pixel step (vertices
  // snapped to the 2^-subpixel_bits grid before interpolation, which GL allows and hardware does).
  enum class Raster { Float, Snapped } raster = Raster::Snapped;
  double sample_shift_px(int width, int height) const;
};

struct StressReference {
  int width = 0, height = 0;
  ImageIds ids;                   // object index + 1 at the pixel centre, 0 = background
  std::vector<double> exact;      // rgb per pixel, double precision (0 for background)
  std::vector<double> float32;    // rgb: the same formula in float32
  std::vector<double> allowance;  // rgb: absolute allowance of the built-ins and the varyings' interpolation
  std::vector<double> sampling;   // rgb: how far the value moves within the rasteriser's sub-pixel snapping
  size_t non_finite = 0;          // pixels whose exact value is NaN or Inf (the truth must be finite)
};

StressReference render_stress_reference(const Scene& scene, const std::vector<Light>& lights, int width, int height,
                                        const ReferenceOptions& options, const PrecisionModel& precision);

// The per-pixel allowance of one shading point (exposed for its tests): `position_error` and
// `normal_error` are the absolute errors of the interpolated position and unit normal (0 at vertices).
glm::dvec3 arithmetic_allowance(const glm::dvec3& p, const glm::dvec3& n, const glm::dvec3& e, const Material& m,
                                const std::vector<FrameLight<double>>& lights, double min_light_distance, LightingTerms terms,
                                double position_error, double normal_error);

}  // namespace shadebench
