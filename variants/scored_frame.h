#pragma once
// One variant's scored frame of a scene, outside any sweep: the scene uploaded on the arrays path, the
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

// Throws std::runtime_error (a GL error, a program that does not build).
ScoredFrame render_scored_frame(const VariantInfo& variant, const Scene& scene, const std::vector<Light>& lights, int width,
                                int height, bool camera_relative, bool all_guards,
                                Specialization specialization = Specialization::Uniform);

}  // namespace shadebench
