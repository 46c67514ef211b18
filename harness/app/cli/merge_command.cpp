#include "harness/app/cli/merge_command.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <set>

#include "harness/app/compare/sibling_timing.h"
#include "harness/app/run_folder/meta.h"
#include "harness/app/run_folder/run_folder.h"
#include "harness/core/atomic_file.h"
#include "harness/core/input_error.h"

namespace shadebench {
namespace fs = std::filesystem;

std::string merge_usage() {
  return "usage: shadebench merge OUT_DIR RUN_DIR...\n"
         "  Joins shard run folders (shadebench run --shard I/N) into OUT_DIR. Every run must have the same\n"
         "  configuration (but its shard), renderer and calibration, every process finished, and no case may\n"
         "  appear twice. Shard j's processes are renumbered (j - 1) P + k, P the processes of each, so that\n"
         "  every process stays one sample.\n";
}

namespace {
nlohmann::json config_of(const RunFolder& r) {
  nlohmann::json c = r.meta.value("config", nlohmann::json::object());
  c.erase("shard");
  return c;
}

// Every run of the same configuration (but its shard), renderer and calibration, finished, given once,
// and no case in two.
void check_mergeable(const std::vector<RunFolder>& runs) {
  const nlohmann::json config = config_of(runs[0]);
  const size_t per_run = runs[0].planned_processes();
  for (const auto& r : runs) {
    const nlohmann::json c = config_of(r);
    for (auto it = config.begin(); it != config.end(); ++it)
      if (!c.contains(it.key()) || c[it.key()] != it.value())
        throw InputError("merge: " + r.dir + " was run with another configuration than " + runs[0].dir + " (field '" + it.key() + "')");
    if (r.renderer() != runs[0].renderer())
      throw InputError("merge: " + r.dir + " ran on '" + r.renderer() + "', " + runs[0].dir + " on '" + runs[0].renderer() + "'");
    if (r.meta.value("calibration", nlohmann::json::object()) != runs[0].meta.value("calibration", nlohmann::json::object()))
      throw InputError("merge: " + r.dir + " measured another calibration than " + runs[0].dir);
    if (r.finished_processes().size() != per_run)
      throw InputError("merge: " + r.dir + " finished " + std::to_string(r.finished_processes().size()) + " of its " +
                       std::to_string(per_run) + " processes (run --resume --out " + r.dir + " first)");
  }
  std::set<std::string> seen, dirs;
  for (const auto& r : runs) {
    if (!dirs.insert(fs::weakly_canonical(r.dir).string()).second) throw InputError("merge: '" + r.dir + "' is given twice");
    if (r.cases.empty()) throw InputError("merge: " + r.dir + "/results.csv: no cases (an empty or unfinished run)");
    for (const auto& c : r.cases)
      if (!seen.insert(c.id).second) throw InputError("merge: case '" + c.id + "' appears in more than one run (" + r.dir + ")");
  }
}

// Shard j's processes renumbered (j - 1) P + k, so that every process stays one sample.
RunFolder merged_run(const std::vector<RunFolder>& runs) {
  const uint32_t per_run = static_cast<uint32_t>(runs[0].planned_processes());
  RunFolder merged;
  merged.meta = runs[0].meta;
  merged.meta["config"]["shard"] = "merged";
  merged.meta["processes"] = nlohmann::json::array();
  merged.meta["merged_from"] = nlohmann::json::array();
  merged.meta["merge_date"] = utc_timestamp_iso();
  for (size_t j = 0; j < runs.size(); ++j) {
    const RunFolder& r = runs[j];
    const uint32_t offset = static_cast<uint32_t>(j) * per_run;
    for (const auto& c : r.cases) {
      merged.cases.push_back(c);
      auto it = r.frames.find(c.id);
      if (it == r.frames.end()) continue;
      for (FrameRecord f : it->second) f.process += offset, merged.frames[c.id].push_back(f);
    }
    for (FrameRecord f : r.calibration) f.process += offset, merged.calibration.push_back(f);
    for (nlohmann::json p : r.meta.value("processes", nlohmann::json::array())) {
      p["index"] = p.value("index", 0u) + offset;
      p["shard_run"] = r.dir;
      merged.meta["processes"].push_back(p);
    }
    const nlohmann::json shard = r.meta.value("config", nlohmann::json::object()).value("shard", nlohmann::json("?"));
    merged.meta["merged_from"].push_back({{"dir", r.dir}, {"shard", shard}, {"date", r.meta.value("date", "?")}});
  }
  merged.meta["config"]["processes"] = per_run * runs.size();
  fill_sibling_timings(merged);  // over the merged processes
  return merged;
}

// Built beside OUT and renamed into place, so that a refusal or a crash leaves no half-merged OUT.
void write_merged(RunFolder& merged, const std::vector<RunFolder>& runs, const std::string& out) {
  fs::path target = fs::absolute(out).lexically_normal();
  if (!target.has_filename()) target = target.parent_path();  // "OUT/" names OUT
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  std::string stage = (target.parent_path() / ("." + target.filename().string() + ".merge-XXXXXX")).string();
  if (!mkdtemp(stage.data())) throw InputError("merge: cannot create a folder beside '" + out + "': " + std::strerror(errno));
  fs::permissions(stage,
                  fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec,
                  ec);  // mkdtemp makes 0700; a run folder reads like any other
  try {
    merged.dir = stage;
    for (const char* sub : {kImagesDir, kScenesDir}) {
      fs::create_directory(fs::path(stage) / sub);
      for (const auto& r : runs) {
        if (!fs::is_directory(fs::path(r.dir) / sub)) continue;
        for (const auto& e : fs::directory_iterator(fs::path(r.dir) / sub)) {
          const std::string name = e.path().filename().string();
          // Regular files only (a planted link is not followed), and no writer's leftovers.
          if (!e.is_regular_file() || e.is_symlink() || is_temporary_name(name)) continue;
          fs::copy_file(e.path(), fs::path(stage) / sub / name, fs::copy_options::overwrite_existing);
        }
      }
    }
    write_tables(merged);
    write_meta(merged);
    fs::rename(stage, target);  // replaces an empty OUT
  } catch (...) {
    fs::remove_all(stage, ec);
    throw;
  }
}
}  // namespace

int run_merge(const std::vector<std::string>& args) {
  if (args.size() < 2) throw InputError("merge: needs OUT_DIR and at least one RUN_DIR (see shadebench merge --help)");
  const std::string out = args[0];
  if (fs::exists(out) && !fs::is_empty(out)) throw InputError("merge: '" + out + "' exists and is not empty");
  std::vector<RunFolder> runs;
  for (size_t i = 1; i < args.size(); ++i) runs.push_back(read_run_folder(args[i]));
  check_mergeable(runs);  // everything before anything is written
  RunFolder merged = merged_run(runs);
  write_merged(merged, runs, out);
  std::cout << "merged " << runs.size() << " runs, " << merged.cases.size()
            << " cases\nrun folder: " << fs::absolute(out).lexically_normal().string() << "\n";
  return 0;
}

}  // namespace shadebench
