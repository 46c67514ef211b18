#pragma once
// A run folder as `compare` and `merge` read it: meta.json, results.csv and frames.csv.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/output/csv.h"
#include "harness/output/results.h"

namespace shadebench {

struct RunData {
  std::string dir;
  nlohmann::json meta;
  CsvTable results;
  std::map<std::string, std::vector<FrameSample>> frames;  // by case id
  std::string renderer() const;  // GL_RENDERER + " / " + GL_VERSION
  // How many CPUs the run could use (meta.json cpu.affinity; runs older than that field: cpu.cores, as
  // they ran unpinned); 0 when unknown. llvmpipe sizes its thread pool by it: with one CPU it has no
  // worker threads, so runs with different counts measured different work.
  int cpu_count() const;
  const std::vector<std::string>* row(const std::string& case_id) const;
  std::string cell(const std::vector<std::string>& row, const std::string& column) const;
};

// Throws InputError naming the file (missing folder, unreadable or malformed CSV or JSON).
RunData load_run(const std::string& dir);

// Several runs of one configuration as one baseline: the first run's results rows (status, quality),
// and the frames of every run, run k's rounds renumbered 100000 k + round so that each keeps its own
// rounds and calibration. Throws InputError when the runs' renderers or CPU counts differ.
//
// Why: on a machine that switches speed states, a new run may share no state with one baseline run
// but find it among the last few (measured on stored ci runs: pooling the last 2-3 runs judged 12 of
// 17-18 new runs instead of 9 of 19).
RunData pool_runs(const std::vector<RunData>& runs);

// The configuration that identifies a case across runs (scene, triangles, lights, variant, size,
// backend, colour format).
std::string case_key(const RunData& run, const std::vector<std::string>& row);

// Whether a case row samples a texture of its own (texture_bytes > 0): compare's textured cases, which
// take calibration-texture as their low rung (harness/calibration/texture_workload.h).
bool has_own_texture(const RunData& run, const std::vector<std::string>& row);

}  // namespace shadebench
