#pragma once
// The cases of a sweep, in the order they are run in every round.
#include <string>
#include <vector>

#include "harness/cli/run_options.h"
#include "scenes/scene_spec.h"

namespace shadebench {

struct PlannedCase {
  size_t scene_index;          // into SweepPlan::scenes
  size_t requested_triangles;  // what the user asked for (0: the scene's own)
  size_t triangles;            // what the generator makes of it
  size_t lights;
  Size size;
  std::string variant;
  std::string id;              // stable, from the configuration
};

struct SweepPlan {
  std::vector<SceneSpec> scenes;
  std::vector<PlannedCase> cases;
};

// Loads and validates every scene, checks memory, and lists the cases. Throws InputError.
SweepPlan plan_sweep(const RunOptions& options);
std::string case_id(const std::string& scene, size_t triangles, size_t lights, const std::string& variant, Size size);
// Bytes the kernel says are available (MemAvailable), 0 if unknown.
size_t available_memory_bytes();

}  // namespace shadebench
