#include "harness/compare/run_data.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/input_error.h"
#include "harness/timing/cpu_affinity.h"

namespace shadebench {
namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read (missing or not a run folder)");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

std::string RunData::renderer() const {
  if (!meta.contains("gl")) return "unknown";
  return meta["gl"].value("renderer", "?") + " / " + meta["gl"].value("version", "?");
}

int RunData::cpu_count() const {
  if (!meta.contains("cpu")) return 0;
  const auto& cpu = meta["cpu"];
  if (!cpu.contains("affinity") || !cpu["affinity"].is_string()) return cpu.value("cores", 0);
  try {
    return static_cast<int>(parse_cpu_list(cpu["affinity"].get<std::string>(), dir + "/meta.json cpu.affinity").size());
  } catch (const InputError&) {
    return 0;
  }
}

const std::vector<std::string>* RunData::row(const std::string& case_id) const {
  int c = results.column("case");
  for (const auto& r : results.rows)
    if (r[c] == case_id) return &r;
  return nullptr;
}

std::string RunData::cell(const std::vector<std::string>& row, const std::string& column) const {
  int c = results.column(column);
  return c < 0 ? "" : row[c];
}

std::string case_key(const RunData& run, const std::vector<std::string>& row) {
  std::string key;
  for (const char* col : {"scene", "triangles", "lights", "variant", "width", "height", "backend", "color_format"})
    key += run.cell(row, col) + "|";
  return key;
}

bool has_own_texture(const RunData& run, const std::vector<std::string>& row) {
  return std::strtod(run.cell(row, "texture_bytes").c_str(), nullptr) > 0;
}

RunData pool_runs(const std::vector<RunData>& runs) {
  if (runs.empty()) throw InputError("compare: no baseline run");
  RunData pooled = runs.front();
  for (size_t k = 1; k < runs.size(); ++k) {
    const RunData& r = runs[k];
    if (r.renderer() != pooled.renderer())
      throw InputError("compare: the baseline runs differ in renderer: '" + pooled.renderer() + "' in " + pooled.dir + ", '" +
                       r.renderer() + "' in " + r.dir);
    if (r.cpu_count() != pooled.cpu_count())
      throw InputError("compare: the baseline runs differ in CPUs: " + std::to_string(pooled.cpu_count()) + " in " + pooled.dir +
                       ", " + std::to_string(r.cpu_count()) + " in " + r.dir);
    const uint32_t offset = static_cast<uint32_t>(100000 * k);
    for (const auto& [id, frames] : r.frames)
      for (FrameSample f : frames) {
        f.round += offset;
        pooled.frames[id].push_back(f);
      }
    pooled.dir += "+" + r.dir;
  }
  return pooled;
}

RunData load_run(const std::string& dir) {
  if (!std::filesystem::is_directory(dir)) throw InputError(dir + ": no such run folder");
  RunData run;
  run.dir = dir;
  const std::string meta_path = dir + "/meta.json", results_path = dir + "/results.csv", frames_path = dir + "/frames.csv";
  try {
    run.meta = nlohmann::json::parse(slurp(meta_path));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(meta_path + ": malformed JSON: " + e.what());
  }
  try {
    run.results = parse_csv(slurp(results_path), results_path);
    CsvTable frames = parse_csv(slurp(frames_path), frames_path);
    for (const char* col : {"case", "scene", "triangles", "lights", "variant", "width", "height", "backend",
                            "color_format", "status"})
      if (run.results.column(col) < 0) throw InputError(results_path + ": no '" + col + "' column");
    int fc = frames.column("case"), fr = frames.column("round"), ff = frames.column("frame"), fm = frames.column("ms");
    if (fc < 0 || fr < 0 || ff < 0 || fm < 0) throw InputError(frames_path + ": needs the columns case,round,frame,ms");
    const int fcpu = frames.column("cpu_ms"), ft = frames.column("t_s");  // optional: older runs lack them
    auto optional_number = [](const std::vector<std::string>& r, int col) {
      return col < 0 || r[col].empty() ? std::numeric_limits<double>::quiet_NaN() : std::stod(r[col]);
    };
    for (size_t i = 0; i < frames.rows.size(); ++i) {
      const auto& r = frames.rows[i];
      try {
        run.frames[r[fc]].push_back({static_cast<uint32_t>(std::stoul(r[fr])), static_cast<uint32_t>(std::stoul(r[ff])),
                                     std::stod(r[fm]), optional_number(r, fcpu), optional_number(r, ft)});
      } catch (const std::exception&) {
        throw InputError(frames_path + ": row " + std::to_string(i + 2) + ": not a number");
      }
    }
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    throw InputError(e.what());
  }
  return run;
}

}  // namespace shadebench
