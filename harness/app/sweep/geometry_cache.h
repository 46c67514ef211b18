#pragma once
// Scenes built once per (scene, requested triangles) and uploaded once per draw path, shared by every
// case that draws them.
#include <map>
#include <memory>
#include <utility>

#include "harness/app/sweep/plan.h"
#include "harness/gl/gpu_scene.h"

namespace shadebench {

class GeometryCache {
 public:
  explicit GeometryCache(const SweepPlan& plan) : plan_(plan) {}
  const Scene& scene(const PlannedCase& c);
  const GpuGeometry& upload(const PlannedCase& c, DrawPath path);  // throws std::runtime_error (GL)

 private:
  struct Entry {
    Scene scene;
    std::unique_ptr<GpuGeometry> arrays, elements;
  };
  Entry& entry(const PlannedCase& c);
  const SweepPlan& plan_;
  std::map<std::pair<size_t, size_t>, Entry> entries_;
};

}  // namespace shadebench
