#include "harness/app/sweep/runner.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>

#include "harness/app/run_folder/meta.h"
#include "harness/app/run_folder/run_folder.h"
#include "harness/app/run_folder/run_lock.h"
#include "harness/app/sweep/case_setup.h"
#include "harness/app/sweep/plan.h"
#include "harness/app/sweep/processes.h"
#include "harness/app/sweep/progress.h"
#include "harness/app/sweep/rounds.h"
#include "harness/app/sweep/scoring.h"
#include "harness/core/atomic_file.h"
#include "harness/core/cpu_affinity.h"
#include "harness/core/file_names.h"
#include "harness/core/input_error.h"
#include "harness/gl/calibration.h"
#include "harness/gl/context.h"
#include "harness/gl/gl_info.h"
#include "scenes/generators.h"
#include "scenes/resolved_scene.h"
#include "variants/variant.h"

namespace shadebench {
namespace fs = std::filesystem;

namespace {
CaseResult base_result(const PlannedCase& c, const SweepPlan& plan, const SweepConfig& config, const GlInfo& info, ClockKind clock) {
  CaseResult r;
  r.id = c.id;
  r.scene = plan.scenes[c.scene].name;
  r.variant = c.variant;
  r.specialization = c.specialization;
  if (c.lightmap_density > 0) r.lightmap_density = c.lightmap_density;
  r.backend = to_string(config.backend);
  r.renderer = info.renderer;
  r.clock = config.time ? to_string(clock) : "";
  r.color_format = to_string(config.color_format);
  r.draw_path = to_string(config.draw);
  r.requested_triangles = c.requested_triangles;
  r.triangles = c.triangles;
  r.lights = c.lights;
  r.width = c.size.width;
  r.height = c.size.height;
  // An approximation's exact sibling, when the plan has it (in whatever order --variants gave them).
  if (const VariantInfo* v = find_variant(c.variant); v && v->approximation())
    for (const PlannedCase& s : plan.cases)
      if (s.variant == v->exact_sibling && s.scene == c.scene && s.requested_triangles == c.requested_triangles && s.lights == c.lights &&
          s.size == c.size && s.specialization == c.specialization)
        r.sibling_case = s.id;
  return r;
}

// The case's scene configuration as the scene file that reproduces it, written once per configuration
// (scenes/NAME-tT-lL.json); returns its path relative to the run folder.
std::string write_resolved_scene(const PlannedCase& c, const SweepPlan& plan, const Scene& scene, const std::string& run_dir) {
  const SceneSpec& spec = plan.scenes[c.scene];
  const std::string name = resolved_scene_file_name(spec.name, c.triangles, c.lights);
  const fs::path path = fs::path(run_dir) / kScenesDir / name;
  if (!fs::exists(path)) {
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);
    const auto lights = scene_lights(spec, static_cast<int>(c.lights), scene);
    write_file_atomic(path_inside(path.parent_path().string(), name),
                      resolved_scene_json(spec, scene, c.requested_triangles, lights).dump(2) + "\n");
  }
  return std::string(kScenesDir) + "/" + name;
}

size_t cpu_count(const nlohmann::json& affinity) {
  try {
    return affinity.is_string() ? parse_cpu_list(affinity.get<std::string>(), "meta.json cpu.affinity").size() : 0;
  } catch (const InputError&) {
    return 0;
  }
}

// What must not change between the processes of one run: the machine, the renderer, how many CPUs it
// may use (llvmpipe's threads follow them), and the binary itself.
nlohmann::json identity(const nlohmann::json& meta) {
  auto at = [&](const char* a, const char* b) { return meta.contains(a) && meta[a].contains(b) ? meta[a][b] : nlohmann::json(); };
  return {{"host", meta.value("host", "")},
          {"renderer", at("gl", "renderer")},
          {"gl version", at("gl", "version")},
          {"CPU count", cpu_count(at("cpu", "affinity"))},
          {"binary", at("build", "binary_hash")}};
}

nlohmann::json new_meta(const SweepConfig& config, const GlInfo& info, ClockKind clock) {
  nlohmann::json meta = environment_json(info);
  meta["schema"] = kRunSchema;
  meta["date"] = utc_timestamp_iso();
  meta["command_line"] = config.command_line;
  meta["config"] = config.to_json();
  meta["clock"] = to_string(clock);
  meta["reference_cache"] = config.ref_cache_dir;
  meta["calibration"] = {{"version", Calibration::kVersion}, {"frames_per_round", kCalibrationFrames}};
  meta["variants"] = nlohmann::json::array();
  for (const auto& v : variant_registry()) meta["variants"].push_back({{"name", v.name}, {"summary", v.summary}});
  meta["processes"] = nlohmann::json::array();
  return meta;
}

// The folder a process continues must hold this very run: the same configuration, calibration,
// machine, renderer, CPUs and binary (`environment`: this process's, from environment_json).
void check_same_run(const RunFolder& run, const SweepConfig& config, const nlohmann::json& environment) {
  const nlohmann::json then = run.meta.value("config", nlohmann::json::object()), now = config.to_json();
  for (auto it = now.begin(); it != now.end(); ++it)
    if (!then.contains(it.key()) || then[it.key()] != it.value())
      throw InputError("--out: '" + run.dir + "' holds a run of another configuration (" + it.key() + ": " +
                       (then.contains(it.key()) ? then[it.key()].dump() : "absent") + " there, " + it.value().dump() + " now)");
  const int version = run.meta.value("calibration", nlohmann::json::object()).value("version", 0);
  if (version != Calibration::kVersion)
    throw InputError("--out: '" + run.dir + "' measured calibration version " + std::to_string(version) + ", this build " +
                     std::to_string(Calibration::kVersion));
  const nlohmann::json then_id = identity(run.meta), now_id = identity(environment);
  for (auto it = now_id.begin(); it != now_id.end(); ++it)
    if (then_id[it.key()] != it.value())
      throw InputError("--out: '" + run.dir + "' was measured with another " + it.key() + " (" + then_id[it.key()].dump() + " there, " +
                       it.value().dump() + " now): one run folder holds the processes of one machine and binary");
}

nlohmann::json& process_record(RunFolder& run, uint32_t process) {
  for (auto& p : run.meta["processes"])
    if (p.value("index", 0u) == process) return p;
  run.meta["processes"].push_back({{"index", process}});
  return run.meta["processes"].back();
}

std::string summary_line(const RunFolder& run) {
  size_t ok = 0, skipped = 0, failed = 0;
  for (const auto& c : run.cases) {
    ok += c.status == CaseStatus::Ok;
    skipped += c.status == CaseStatus::Skipped;
    failed += c.status == CaseStatus::Failed;
  }
  return std::to_string(run.cases.size()) + " cases (" + std::to_string(ok) + " ok, " + std::to_string(skipped) + " skipped, " +
         std::to_string(failed) + " failed) on " + run.meta.value("gl", nlohmann::json::object()).value("renderer", "?") + ", clock " +
         run.meta.value("clock", "?");
}

// 1 when a case failed or rendered NaN/Inf pixels (said on stderr), else 0.
int exit_status(const RunFolder& run, bool say) {
  size_t failed = 0, nonfinite = 0;
  for (const auto& c : run.cases) {
    failed += c.status == CaseStatus::Failed;
    nonfinite += c.nan_pixels.value_or(0) + c.inf_pixels.value_or(0) > 0;
  }
  if (say && nonfinite) std::cerr << "shadebench: " << nonfinite << " case(s) rendered NaN or Inf pixels (see nan_pixels, inf_pixels)\n";
  return failed || nonfinite ? 1 : 0;
}
}  // namespace

int run_process(const SweepConfig& config, uint32_t process) {
  const SweepPlan plan = plan_sweep(config);                            // every scene file and option checked before any GL or output
  std::unique_ptr<GlContext> context = create_context(config.backend);  // ContextError: exit 2, nothing written
  const GlInfo info = query_gl_info();
  const int max_size = info.max_framebuffer_size();
  for (const Size& s : config.sizes)
    if (s.width > max_size || s.height > max_size)
      throw InputError("--size: " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                       " exceeds this context's maximum framebuffer size of " + std::to_string(max_size));
  const ClockKind clock = resolve_clock(config.clock, info.software_rasteriser);

  RunFolder run;
  if (fs::is_directory(config.out_dir)) lock_run_folder(config.out_dir);  // held already when this run started the process
  if (holds_run(config.out_dir)) {
    run = read_run_folder(config.out_dir);
    check_same_run(run, config, environment_json(info));
    if (run.finished_processes().count(process))
      throw InputError("--process: " + std::to_string(process) + " of '" + config.out_dir + "' is already measured");
    run.drop_process(process);  // what an interrupted attempt left
  } else {
    if (process != 1)
      throw InputError("--process: " + std::to_string(process) + ": '" + config.out_dir + "' holds no run yet (process 1 creates it)");
    std::error_code ec;
    fs::create_directories(fs::path(config.out_dir) / kImagesDir, ec);
    if (ec) throw InputError("--out: cannot create '" + config.out_dir + "': " + ec.message());
    lock_run_folder(config.out_dir);
    if (!holds_only_run_leftovers(config.out_dir))
      throw InputError("--out: '" + config.out_dir + "' is not empty and holds no run (choose an empty or new folder)");
    run.dir = config.out_dir;
    run.meta = new_meta(config, info, clock);
    write_tables(run);  // empty, before meta.json: a folder with a meta.json can always be read
  }
  {
    nlohmann::json& record = process_record(run, process);
    record["start"] = utc_timestamp_iso();
    record["pid"] = getpid();
    record["cpus"] = format_cpu_list(allowed_cpus());
  }
  write_meta(run);

  const RenderTargets targets(config.sizes, config.color_format);
  const Calibration calibration;
  GeometryCache geometry(plan);
  CaseSetup setup(plan, geometry, targets);
  ReferenceProvider references(config.ref_cache_dir, static_cast<int>(config.ref_spp));
  const std::string images = (fs::path(run.dir) / kImagesDir).string();

  // Every case is set up (or restored) before the first timed round, so that the rounds run back to
  // back with nothing heavy between a case's frames. A new row is written at once, so that an
  // interruption keeps its scores; what this process changes in a kept row (a case that no longer
  // prepares) is written when the process ends, as its frames are.
  std::vector<std::optional<CaseResult>> rows(plan.cases.size()), on_disk(plan.cases.size());
  for (size_t i = 0; i < plan.cases.size(); ++i)
    if (const CaseResult* kept = run.find(plan.cases[i].id)) rows[i] = on_disk[i] = *kept;
  auto collect = [](const std::vector<std::optional<CaseResult>>& from) {
    std::vector<CaseResult> out;
    for (const auto& r : from)
      if (r) out.push_back(*r);
    return out;
  };
  Progress progress(plan.cases.size() * (1 + (config.time ? config.rounds : 0)), !config.quiet);
  size_t step = 0;
  std::vector<std::unique_ptr<PreparedCase>> prepared(plan.cases.size());
  for (size_t i = 0; i < plan.cases.size(); ++i) {
    const PlannedCase& c = plan.cases[i];
    progress.step(step++, "set up " + c.id);
    const bool kept = rows[i].has_value();
    CaseResult& r = kept ? *rows[i] : rows[i].emplace(base_result(c, plan, config, info, clock));
    try {
      if (kept) {
        if (r.status == CaseStatus::Ok && config.time) prepared[i] = setup.restore(c, r);
      } else {
        r.scene_file = write_resolved_scene(c, plan, geometry.scene(c), run.dir);
        if (std::string why = setup.unsupported_reason(c); !why.empty()) {
          r.status = CaseStatus::Skipped;
          r.note = why;
        } else {
          // Without timed frames there is nothing for the draw-path probe to choose for.
          prepared[i] = setup.prepare(c, config.time ? config.draw : DrawChoice::Arrays, r);
          score_case(c, *prepared[i], targets.scored(c.size), geometry.scene(c), config.score ? &references : nullptr, images, r);
        }
      }
    } catch (const WriteError&) {
      throw;  // the run folder cannot take more: exit 2, and --resume continues once there is room
    } catch (const std::bad_alloc&) {
      r.status = CaseStatus::Failed, r.note = "out of memory";
      prepared[i].reset();
    } catch (const std::exception& e) {
      r.status = CaseStatus::Failed, r.note = e.what();
      prepared[i].reset();
    }
    if (!kept && r.status != CaseStatus::Failed) {  // a failure is written with the process's end, and retried if it never comes
      on_disk[i] = r;
      run.cases = collect(on_disk);
      write_tables(run);
    }
  }
  run.cases = collect(rows);  // every planned case has its row now, in plan order

  if (config.time) {
    std::vector<TimedCase> timed;
    for (size_t i = 0; i < plan.cases.size(); ++i)
      if (prepared[i] && run.cases[i].status == CaseStatus::Ok)
        timed.push_back(TimedCase{&plan.cases[i], prepared[i].get(), &run.cases[i], &run.frames[plan.cases[i].id]});
    // Nothing is written until the process ends: an interrupted process is measured again from its start.
    run_rounds(process, config, clock, targets, calibration, timed, run.calibration,
               [&](const std::string& what) { progress.step(step++, what); });
  }
  progress.finish();
  process_record(run, process)["end"] = utc_timestamp_iso();
  if (run.finished_processes().size() == config.processes)  // the last process notes the caps
    for (auto& c : run.cases) {
      const std::string capped = c.status == CaseStatus::Ok ? capped_note(run.frames[c.id], config) : "";
      if (!capped.empty() && c.note.find(capped) == std::string::npos) c.note += (c.note.empty() ? "" : "; ") + capped;
    }
  write_meta(run);  // the end record first: until the frames land too, the process counts as interrupted
  write_tables(run);
  return exit_status(run, false);
}

int run_sweep(const SweepConfig& input) {
  SweepConfig config = input;
  // Before any GL context exists, so that the driver's threads inherit the mask (children pin again).
  pin_to_cpus(config.pinned_cpus);
  if (config.out_dir.empty()) config.out_dir = new_run_name("");
  if (config.only_process > 0) {
    const int status = run_process(config, static_cast<uint32_t>(config.only_process));
    if (!config.quiet)
      std::cerr << "shadebench: process " << config.only_process << " of " << config.processes << " measured into " << config.out_dir
                << "\n";
    return status;
  }
  (void)plan_sweep(config);  // bad input is reported once, before any process starts
  const bool fresh_folder = !fs::exists(config.out_dir);
  std::vector<uint32_t> missing;
  if (config.resume && !holds_run(config.out_dir) && !(fs::is_directory(config.out_dir) && holds_only_run_leftovers(config.out_dir)))
    throw InputError("--resume: '" + config.out_dir + "' holds no run to continue");
  if (!config.resume && fs::exists(config.out_dir) && !holds_run(config.out_dir) &&
      !(fs::is_directory(config.out_dir) && holds_only_run_leftovers(config.out_dir)))
    throw InputError("--out: '" + config.out_dir + "' is not empty and holds no run (choose an empty or new folder)");
  std::error_code ec;
  fs::create_directories(config.out_dir, ec);
  if (ec) throw InputError("--out: cannot create '" + config.out_dir + "': " + ec.message());
  lock_run_folder(config.out_dir);  // every process of this run works under it
  // A start refused before meta.json (no GL context, a size the driver refuses) leaves no folder behind.
  struct RemoveIfUnstarted {
    const std::string& dir;
    bool armed;
    ~RemoveIfUnstarted() {
      std::error_code e;
      if (armed && !holds_run(dir) && holds_only_run_leftovers(dir)) fs::remove_all(dir, e);
    }
  } cleanup{config.out_dir, fresh_folder};
  if (config.resume && !holds_run(config.out_dir)) {
    std::cerr << "shadebench: " << config.out_dir << " was interrupted before its first record: starting it\n";
    for (uint32_t k = 1; k <= config.processes; ++k) missing.push_back(k);
  } else if (config.resume) {
    const RunFolder run = read_run_folder(config.out_dir);
    check_same_run(run, config, run.meta);  // each process checks its machine and binary itself
    const std::set<uint32_t> done = run.finished_processes();
    for (uint32_t k = 1; k <= config.processes; ++k)
      if (!done.count(k)) missing.push_back(k);
    std::cerr << "shadebench: resuming " << config.out_dir << ": " << done.size() << " of " << config.processes << " processes measured, "
              << run.cases.size() << " cases set up\n";
  } else {
    if (holds_run(config.out_dir))
      throw InputError("--out: '" + config.out_dir + "' already holds a run (--resume continues it; or choose another --out)");
    for (uint32_t k = 1; k <= config.processes; ++k) missing.push_back(k);
  }
  int status = 0;
  if (config.processes == 1 && !missing.empty())
    status = run_process(config, 1);
  else if (!missing.empty())
    status = run_processes(config.command_line, config.out_dir, missing);
  if (status == 2) return 2;
  const RunFolder run = read_run_folder(config.out_dir);
  std::cout << "shadebench: " << summary_line(run) << "\n"
            << "run folder: " << fs::absolute(config.out_dir).lexically_normal().string() << "\n";
  return std::max(status, exit_status(run, true));
}

}  // namespace shadebench
