#pragma once
// Image error of a render against the reference (docs/metrics.md), on linear R, G, B clamped to [0, 1]:
// RMSE, PSNR (peak 1), MAE, max error and its pixel, SSIM, FLIP, and the interior-only RMSE/PSNR from
// the object-id maps. NaN and Inf are counted before this (image.h, count_non_finite).
#include <cstddef>
#include <vector>

#include "harness/core/image.h"

namespace shadebench {

struct ErrorMetrics {
  double rmse = 0, psnr_db = 0, mae = 0, max_abs_err = 0;
  int max_abs_err_x = 0, max_abs_err_y = 0;
  double ssim = 1, flip_mean = 0;
  double interior_rmse = 0, interior_psnr_db = 0;  // NaN when no pixel is interior
  size_t interior_pixels = 0, coverage_mismatch_pixels = 0;
};

// Throws std::invalid_argument when sizes differ (never a number for mismatched images).
ErrorMetrics compare_images(const ImageRgbaF& render, const ImageIds& render_ids, const ImageRgbaF& reference,
                            const ImageIds& reference_ids);

struct BasicError {
  double rmse = 0, psnr_db = 0, mae = 0, max_abs_err = 0;
  int max_x = 0, max_y = 0;
};
// Over R, G, B of the clamped values; `mask` (optional, width * height) selects the pixels used.
BasicError basic_error(const ImageRgbaF& a, const ImageRgbaF& b, const std::vector<unsigned char>* mask = nullptr);
double psnr_from_rmse(double rmse);  // 20 log10(1 / rmse); +inf for 0

// Interior mask: pixels whose 3x3 neighbourhood shows one and the same object id (not background) in
// both maps. Border pixels (no full neighbourhood) are not interior.
std::vector<unsigned char> interior_mask(const ImageIds& a, const ImageIds& b);

// An approximation against its exact sibling, over the `mask` pixels (the interior): the share whose
// clamped value differs from the sibling's by more than `threshold` in some channel, and the share whose
// error against the reference (the largest channel's) grew by more than `threshold`. NaN without pixels.
struct SiblingDifference {
  double differ_share = 0, error_grew_share = 0;
};
SiblingDifference sibling_difference(const ImageRgbaF& approximation, const ImageRgbaF& sibling, const ImageRgbaF& reference,
                                     const std::vector<unsigned char>& mask, double threshold);

// SSIM of Wang et al. 2004 on the sRGB-encoded luma (docs/metrics.md); throws std::invalid_argument.
double ssim_srgb_luma(const ImageRgbaF& a, const ImageRgbaF& b);

// LDR FLIP (Andersson et al. 2020) mean at `pixels_per_degree`; `error_map` (optional) receives the
// per-pixel values. Throws std::invalid_argument.
constexpr double kFlipDefaultPixelsPerDegree = 67.0206;  // 0.7 m from a 0.7 m wide 3840-pixel monitor
double flip_ldr(const ImageRgbaF& reference, const ImageRgbaF& test, double pixels_per_degree, std::vector<float>* error_map = nullptr);

}  // namespace shadebench
