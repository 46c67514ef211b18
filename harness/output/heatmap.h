#pragma once
// Error heatmaps for eyes: the per-pixel max |render - reference| over R, G, B (clamped values) mapped
// through viridis, a perceptually uniform colour map, over a fixed range so that heatmaps of different
// variants compare at a glance. The range is written into the PNG's description.
#include <string>

#include "harness/gl/render_target.h"

namespace shadebench {
constexpr float kHeatmapRange = 0.1f;  // absolute error mapped to the top of the colour map
void save_error_heatmap(const ImageRgbaF& render, const ImageRgbaF& reference, const std::string& path);
}  // namespace shadebench
