#pragma once
// Error heatmaps for eyes: per pixel the largest |render - reference| over R, G, B (clamped values)
// through viridis, a perceptually uniform colour map, over a fixed range so that heatmaps of different
// variants compare at a glance. The range is written into the PNG's description.
#include <string>

#include "harness/core/image.h"

namespace shadebench {
constexpr float kHeatmapRange = 0.1f;  // absolute error mapped to the top of the colour map
void save_error_heatmap(const ImageRgbaF& render, const ImageRgbaF& reference, const std::string& path);
}  // namespace shadebench
