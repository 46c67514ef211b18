#pragma once
// One variant's scored frame of a scene, outside any sweep: the scene uploaded on one draw path, the
// variant prepared, frame 0 drawn into an RGBA32F target with object ids. The stress suite and the
// tests render through it.
#include <vector>

#include "harness/core/image.h"
#include "variants/variant.h"

namespace shadebench {

struct ScoredFrame {
  ImageRgbaF color;
  ImageIds ids;
  PrepareStats stats;  // what preparing cost, and the guards it compiled
};

// How the frame is drawn: each default is the sweep's.
struct FrameOptions {
  RenderSwitches switches;
  CaseChoices choices;
  DrawPath draw_path = DrawPath::Arrays;
};

// Throws std::runtime_error (a GL error, a program that does not build).
ScoredFrame render_scored_frame(const VariantInfo& variant, const Scene& scene, const std::vector<Light>& lights, int width, int height,
                                const FrameOptions& options = {});

}  // namespace shadebench
