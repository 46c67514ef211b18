#pragma once
// Work is bounded before it starts: each case's compile, bake and reference cost estimated from the plan
// and a probe of its scene, and refused (InputError naming the option and the estimate) past a stated
// limit, so that no valid-looking command line sets up for minutes or fills a disk (docs/robustness.md).
#include <cstddef>
#include <vector>

#include "harness/app/sweep/config.h"
#include "harness/app/sweep/plan.h"

namespace shadebench {

// Lights and objects that one --specialize constant program folds, together: each is compiled into the
// program as a constant array, and llvmpipe's compile time grows with both (docs/robustness.md); the
// uniform path has no such limit.
constexpr size_t kMaxFoldedValues = 96;
// A lightmap atlas (its charts' boxes at the density, before rings and packing): one 4096^2 page, 128
// MiB as RGBA16F; and the bake's texels x lights (each texel evaluates and shadow-tests every light).
constexpr double kMaxLightmapTexels = 16777216.0;
constexpr double kMaxBakeTexelLights = 268435456.0;  // 2^28
// A reference render's samples x lights (pixels x ref_spp^2 x lights, each a shading evaluation).
constexpr double kMaxReferenceSampleLights = 4294967296.0;  // 2^32

// What the plan learns of a scene from one build at its smallest triangle count.
struct SceneProbe {
  size_t objects = 0;
  const Scene* scene = nullptr;  // the probe's build (charts, for the atlas's size)
};

void check_work_bounds(const SweepConfig& config, const SweepPlan& plan, const std::vector<SceneProbe>& probes);

}  // namespace shadebench
