#include "harness/cli/merge_command.h"

#include <filesystem>
#include <iostream>
#include <map>
#include <set>

#include "harness/compare/run_data.h"
#include "harness/input_error.h"
#include "harness/output/atomic_file.h"
#include "harness/output/meta.h"
#include "harness/output/results.h"

namespace shadebench {
namespace fs = std::filesystem;

std::string merge_usage() {
  return "usage: shadebench merge OUT_DIR RUN_DIR...\n"
         "  Joins shard run folders (shadebench run --shard I/N) into OUT_DIR. Every run must have the same\n"
         "  configuration (but its shard) and renderer, and no case may appear twice. Each shard's rounds are\n"
         "  renumbered (shard k: round + 1000 k) so that they stay distinct; the calibration row pools every\n"
         "  shard's calibration frames.\n";
}

int run_merge(const std::vector<std::string>& args) {
  if (args.size() < 2) throw InputError("merge: needs OUT_DIR and at least one RUN_DIR (see shadebench merge --help)");
  const std::string out = args[0];
  if (fs::exists(out) && !fs::is_empty(out)) throw InputError("merge: '" + out + "' exists and is not empty");
  std::vector<RunData> runs;
  for (size_t i = 1; i < args.size(); ++i) runs.push_back(load_run(args[i]));
  auto config_of = [](const RunData& r) {
    nlohmann::json c = r.meta.value("config", nlohmann::json::object());
    for (const char* k : {"shard", "out_dir", "clock_resolved"}) c.erase(k);
    return c;
  };
  const nlohmann::json config = config_of(runs[0]);
  for (const auto& r : runs) {
    if (config_of(r) != config) {
      nlohmann::json a = config, b = config_of(r);
      std::string field = "?";
      for (auto it = a.begin(); it != a.end(); ++it)
        if (!b.contains(it.key()) || b[it.key()] != it.value()) field = it.key();
      throw InputError("merge: " + r.dir + " was run with another configuration than " + runs[0].dir + " (field '" + field + "')");
    }
    if (r.renderer() != runs[0].renderer())
      throw InputError("merge: " + r.dir + " ran on '" + r.renderer() + "', " + runs[0].dir + " on '" + runs[0].renderer() + "'");
    if (r.results.header != runs[0].results.header) throw InputError("merge: " + r.dir + "/results.csv has other columns");
  }

  std::vector<CaseRecord> records;
  std::map<std::string, std::vector<std::string>> calibration_rows;  // calibration, -dense, -texture: the first run's
  std::set<std::string> seen;
  std::map<std::string, std::vector<FrameSample>> frames;
  const int case_col = runs[0].results.column("case");
  for (size_t k = 0; k < runs.size(); ++k) {
    const RunData& r = runs[k];
    const uint32_t offset = static_cast<uint32_t>(1000 * (k + 1));
    for (const auto& row : r.results.rows) {
      const std::string& id = row[case_col];
      if (r.cell(row, "variant") == "calibration") {
        calibration_rows.emplace(id, row);
        continue;
      }
      if (!seen.insert(id).second) throw InputError("merge: case '" + id + "' appears in more than one run (" + r.dir + ")");
      CaseRecord rec;
      rec.id = id;
      rec.verbatim_row = row;
      records.push_back(rec);
    }
    for (const auto& [id, fs_] : r.frames)
      for (FrameSample f : fs_) {
        f.round += offset;
        frames[id].push_back(f);
      }
    std::error_code ec;
    fs::create_directories(fs::path(out) / "images", ec);
    if (ec) throw InputError("merge: cannot create '" + out + "': " + ec.message());
    if (fs::is_directory(fs::path(r.dir) / "images"))
      for (const auto& e : fs::directory_iterator(fs::path(r.dir) / "images"))
        fs::copy_file(e.path(), fs::path(out) / "images" / e.path().filename(), fs::copy_options::overwrite_existing);
  }
  // The calibration rows: the first run's, with their frame statistics recomputed over every shard, first
  // (calibration, calibration-dense, then calibration-texture, as a run writes them).
  size_t front = 0;
  for (const char* id : {"calibration", "calibration-dense", "calibration-texture"}) {
    auto it = calibration_rows.find(id);
    if (it == calibration_rows.end()) continue;
    std::vector<std::string> calibration_row = it->second;
    CaseRecord calibration;
    calibration.id = id;
    calibration.frames = frames[id];
    CsvTable fresh = results_table({calibration});
    for (const char* col : {"frames", "frame_ms_median", "frame_ms_mean", "frame_ms_p95", "frame_ms_p99", "frame_ms_min",
                            "frame_ms_max", "frame_ms_stddev", "frame_ms_cv", "frame_ms_ci_lo", "frame_ms_ci_hi",
                            "outliers", "rounds_measured", "frame_ms_ci_coverage"})
      calibration_row[runs[0].results.column(col)] = fresh.rows[0][fresh.column(col)];
    CaseRecord rec;
    rec.id = id;
    rec.verbatim_row = calibration_row;
    records.insert(records.begin() + static_cast<std::ptrdiff_t>(front++), rec);
  }
  for (auto& rec : records) rec.frames = frames[rec.id];
  nlohmann::json meta = runs[0].meta;
  meta["config"]["shard"] = "merged";
  meta["merged_from"] = nlohmann::json::array();
  for (const auto& r : runs) meta["merged_from"].push_back({{"dir", r.dir}, {"shard", r.meta["config"].value("shard", "?")},
                                                            {"date", r.meta.value("date", "?")}, {"host", r.meta.value("host", "?")}});
  meta["merge_date"] = utc_timestamp_iso();
  write_file_atomic((fs::path(out) / "meta.json").string(), meta.dump(2) + "\n");
  write_file_atomic((fs::path(out) / "results.csv").string(), to_csv(results_table(records)));
  write_file_atomic((fs::path(out) / "frames.csv").string(), to_csv(frames_table(records)));
  std::cout << "merged " << runs.size() << " runs, " << records.size() - front
            << " cases\nrun folder: " << fs::absolute(out).lexically_normal().string() << "\n";
  return 0;
}

}  // namespace shadebench
