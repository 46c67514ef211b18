#include "harness/sweep/case_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "harness/input_error.h"
#include "scenes/generators.h"

namespace shadebench {

std::string case_id(const std::string& scene, size_t triangles, size_t lights, const std::string& variant, Size size) {
  return scene + "-t" + std::to_string(triangles) + "-l" + std::to_string(lights) + "-" + variant + "-" +
         std::to_string(size.width) + "x" + std::to_string(size.height);
}

size_t available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  size_t kb = 0;
  while (in >> key >> kb) {
    if (key == "MemAvailable:") return kb * 1024;
    in.ignore(256, '\n');
  }
  return 0;
}

SweepPlan plan_sweep(const RunOptions& o) {
  SweepPlan plan;
  for (const auto& name : o.scenes) plan.scenes.push_back(load_scene_spec(name));
  const size_t available = available_memory_bytes();
  for (size_t s = 0; s < plan.scenes.size(); ++s) {
    const SceneSpec& spec = plan.scenes[s];
    const Generator* gen = find_generator(spec.generator);
    // Geometry stays resident for all rounds: the sum over triangle counts must fit.
    double total = 0.0;
    for (size_t t : o.triangles) total += static_cast<double>(gen->estimate_bytes(spec, t));
    if (available > 0 && total > 0.8 * static_cast<double>(available)) {
      char msg[256];
      std::snprintf(msg, sizeof msg, "needs about %.1f GiB for scene '%s', but only %.1f GiB of memory is available",
                    total / 1073741824.0, spec.name.c_str(), static_cast<double>(available) / 1073741824.0);
      std::string list;
      for (size_t t : o.triangles) list += (list.empty() ? "" : ",") + std::to_string(t);
      throw InputError("--triangles: " + list + " " + msg);
    }
    std::vector<size_t> requests = o.triangles;
    if (gen->own_triangle_count && !o.triangles_given) requests = {0};
    std::vector<size_t> exact_seen;
    for (size_t t : requests) {
      size_t exact = gen->exact_triangles(spec, t);
      if (std::find(exact_seen.begin(), exact_seen.end(), exact) != exact_seen.end()) {
        std::fprintf(stderr, "shadebench: scene '%s': --triangles %zu gives the same %zu-triangle mesh as an earlier value; dropped\n",
                     spec.name.c_str(), t, exact);
        continue;
      }
      exact_seen.push_back(exact);
      for (size_t l : o.lights)
        for (const Size& size : o.sizes)
          for (const auto& v : o.variants)
            plan.cases.push_back(PlannedCase{s, t, exact, l, size, v, case_id(spec.name, t ? t : exact, l, v, size)});
    }
  }
  // --shard I/N: a deterministic slice by case index, the same on every machine.
  if (o.shard_count > 1) {
    std::vector<PlannedCase> kept;
    for (size_t i = 0; i < plan.cases.size(); ++i)
      if (i % o.shard_count == o.shard_index - 1) kept.push_back(plan.cases[i]);
    plan.cases = std::move(kept);
  }
  return plan;
}

}  // namespace shadebench
