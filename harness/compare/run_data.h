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
  const std::vector<std::string>* row(const std::string& case_id) const;
  std::string cell(const std::vector<std::string>& row, const std::string& column) const;
};

// Throws InputError naming the file (missing folder, unreadable or malformed CSV or JSON).
RunData load_run(const std::string& dir);

// The configuration that identifies a case across runs (scene, triangles, lights, variant, size,
// backend, colour format).
std::string case_key(const RunData& run, const std::vector<std::string>& row);

}  // namespace shadebench
