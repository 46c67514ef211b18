#pragma once
// A case made ready to draw: its lights laid out once, its variant's programs and resources on one
// draw path, and the preparation columns of its row.
#include <map>
#include <memory>
#include <vector>

#include "harness/app/records/case_result.h"
#include "harness/app/sweep/geometry_cache.h"
#include "harness/core/blob_cache.h"
#include "harness/gl/render_target.h"
#include "harness/gl/shader_program.h"
#include "variants/variant.h"

namespace shadebench {

// Held by pointer: the scene view refers to the lights beside it.
struct PreparedCase {
  PreparedCase() = default;
  PreparedCase(const PreparedCase&) = delete;
  PreparedCase& operator=(const PreparedCase&) = delete;
  std::vector<Light> lights;
  std::unique_ptr<GpuLights> gpu_lights;
  std::unique_ptr<SceneGpu> scene_gpu;
  std::unique_ptr<Variant> variant;
  const GpuGeometry* geometry = nullptr;
  PrepareStats stats;
};

// The render targets of a run: per size, the timed one (--color-format) and the scored one (RGBA32F with
// object ids).
class RenderTargets {
 public:
  RenderTargets(const std::vector<Size>& sizes, ColorFormat timed_format);
  const RenderTarget& timed(Size s) const { return *targets_.at(s).first; }
  const RenderTarget& scored(Size s) const { return *targets_.at(s).second; }
  const RenderTarget& any_timed() const { return *targets_.begin()->second.first; }

 private:
  std::map<Size, std::pair<std::unique_ptr<RenderTarget>, std::unique_ptr<RenderTarget>>> targets_;
};

class CaseSetup {
 public:
  CaseSetup(const SweepPlan& plan, GeometryCache& geometry, const RenderTargets& targets)
      : plan_(plan), geometry_(geometry), targets_(targets), bakes_(plan.bake_cache_dir) {}
  // Empty when the case's variant can draw its scene, else why not (the case is `skipped`).
  std::string unsupported_reason(const PlannedCase& c);
  // Prepares the case on the chosen draw path (Auto: the faster in a short interleaved probe, noted in
  // result.note) and fills result's preparation columns. Throws std::runtime_error.
  std::unique_ptr<PreparedCase> prepare(const PlannedCase& c, DrawChoice draw, CaseResult& result);
  // A case an earlier process set up: prepared again on the draw path its row records.
  std::unique_ptr<PreparedCase> restore(const PlannedCase& c, const CaseResult& result);

 private:
  std::unique_ptr<PreparedCase> prepare_on(const PlannedCase& c, DrawPath path);
  DrawPath probe(const PlannedCase& c, const PreparedCase& arrays, const PreparedCase& elements, CaseResult& result);
  const SweepPlan& plan_;
  GeometryCache& geometry_;
  const RenderTargets& targets_;
  ProgramCache programs_;  // used unless --no-program-cache; outlives no context (the runner's is older)
  BlobCache bakes_;        // baked lightmaps, in memory and beside the reference cache
};

}  // namespace shadebench
