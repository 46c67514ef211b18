#include "harness/app/cli/run_options.h"

#include <algorithm>

#include "harness/app/cli/parse.h"
#include "harness/core/cpu_affinity.h"
#include "harness/core/input_error.h"
#include "harness/gl/gpu_scene.h"
#include "scenes/scene_spec.h"
#include "variants/variant.h"

namespace shadebench {
namespace {
struct Preset {
  const char* name;
  std::vector<std::string> scenes;
  std::vector<size_t> triangles, lights;
  std::vector<Size> sizes;
  DrawChoice draw = DrawChoice::Auto;
  size_t processes = 1, rounds = 3, frames = 20, warmup = 3;
  double min_time_s = 0.5;
  const char* cpus = "all";
};
// The lecture's four variants, named so that a new variant joins a preset only when it is added here.
const std::vector<std::string> kLectureVariants = {"simple", "vertex", "pixel", "lightmap"};
// ci: the quick cases as the gate's workload (docs/ci.md): 20 processes (the samples compare tests) of
// 3 rounds, 9 frames each per case, on one CPU, the draw path pinned so that a gate compares like with like.
const std::vector<Preset>& presets() {
  static const std::vector<Preset> p = {
      {"quick", {"spheres"}, {1000, 10000, 100000}, {1, 8}, {{640, 360}}},
      {"default", {"spheres"}, {1000, 10000, 100000, 1000000}, {1, 8, 64}, {{1280, 720}}},
      {"ci", {"spheres"}, {1000, 10000, 100000}, {1, 8}, {{640, 360}}, DrawChoice::Elements, 20, 3, 9, 2, 0.0, "last"},
      {"full", {"spheres", "bunny"}, {1000, 10000, 100000, 1000000}, {1, 8, 64}, {{1280, 720}}},
  };
  return p;
}
}  // namespace

std::string run_usage() {
  std::string text = R"(usage: shadebench run [options]
Renders every case (scene x triangles x lights x size x variant) headless, times it in interleaved
rounds, renders its scored frame against the reference, and writes a run folder (docs/results.md).
  --preset NAME        quick (24 cases), default (48), ci (the quick cases as the regression gate's
                       workload: 20 processes of 3 rounds, 9 frames a case each, one CPU, indexed
                       draws), full (default over spheres and bunny)
  --scene LIST         built-in scenes (spheres, bunny), scene files (.json) or OBJ files
  --variants LIST      the lecture's simple,vertex,pixel,lightmap (default), or any of: VARIANTS;
                       `approximations` names vertex, pixel and every approximation of them
  --triangles LIST     total triangles, e.g. 1e3,1e4 or 1e3..1e6x10 (default: a scene file's own
                       `triangles`, a mesh's own count, else the preset's)
  --lights LIST        point lights, 1 to 1024, e.g. 1,8,64 or 1..1024x4 (default: a scene file's
                       `lights.count`, else the preset's)
  --size LIST          WIDTHxHEIGHT, e.g. 640x360,1280x720
  --frames N           measured frames per case and process, at least (default 20)
  --min-time S         measured seconds per case and process, at least (default 0.5)
  --max-time S         cap on measured seconds per case and process (default 10)
  --warmup N           unmeasured frames per case and round (default 3)
  --rounds N           interleaved rounds per process (default 3)
  --processes N        fresh processes, one after the other, each measuring every case in its
                       rounds: the independent samples compare tests (default 1; ci: 20)
  --cpus LIST          all (default), last (the highest-numbered CPU this process may use; ci) or a
                       list such as 1 or 0,2-3. llvmpipe sizes its threads by them
  --clock MODE         auto (timer queries on real GPUs, the wall clock on software rasterisers),
                       wall, gpu
  --color-format F     the timed target: rgba8 (default), rgba16f, rgba32f
  --draw PATH          auto (default: per case, the faster in a short interleaved probe), arrays
                       (unindexed) or elements (indexed); the draw_path column says which ran
  --backend B          egl (default, no display), osmesa, glfw (needs an X display)
  --out DIR            the run folder (default results/<UTC time>-<id>)
  --resume             continue the run in --out: every process it lacks (an interrupted one again
                       from its start); set-up and scored cases are kept
  --process K          measure only process K of --processes into --out (what --processes and
                       shadebench ab run)
  --shard I/N          run a deterministic 1/N of the cases (index % N == I - 1); join with merge
  --ref-spp N          reference supersampling: N x N stratified samples per pixel (default 1)
  --ref-cache DIR      where references are cached (default results/.cache/reference; none: off)
  --no-error           no reference and no image metrics (the scored frame is still saved)
  --no-timing          no timed frames
  --no-camera-relative world positions on the GPU (the old path; a scene far from the origin breaks)
  --guards auto|all    trap guards: those the scene can reach (default), or all (results.csv guards)
  --specialize LIST    uniform (default: lights and materials read from buffers) and/or constant
                       (their values folded into the program); a sweep axis (specialization column)
  --lightmap-density LIST  texels per world unit of the lightmap's atlas (default 16); a sweep
                       axis of the variants that bake (lightmap_density column)
  --lightmap-format rgba16f|rgba32f  how the lightmap is stored (default rgba16f)
  --no-program-cache   every case compiles its own programs (default: one per distinct source)
  --no-cull            every light evaluated for every object (default: only the lights that reach
                       it, under uniform; lights_shaded_avg says how many)
  --no-frustum-cull    every object drawn (default: those whose bounds meet the view)
  --quiet              no progress line
Lists are comma-separated; explicit options override the preset's values.
)";
  std::string names;
  for (const auto& v : variant_registry()) names += (names.empty() ? "" : ",") + v.name;
  text.replace(text.find("VARIANTS"), 8, names);
  return text;
}

SweepConfig parse_run_options(const std::vector<std::string>& args) {
  SweepConfig c;
  for (size_t i = 0; i < args.size(); ++i)  // the preset first: the other options override it
    if (args[i] == "--preset") {
      if (i + 1 >= args.size()) throw InputError("--preset: missing value");
      c.preset = args[i + 1];
    }
  const Preset* preset = nullptr;
  for (const auto& p : presets())
    if (c.preset == p.name) preset = &p;
  if (!preset) throw InputError("--preset: unknown preset '" + c.preset + "' (known: quick, default, ci, full)");
  c.scenes = preset->scenes;
  c.variants = kLectureVariants;
  c.triangles = preset->triangles;
  c.lights = preset->lights;
  c.sizes = preset->sizes;
  c.draw = preset->draw;
  c.processes = preset->processes;
  c.rounds = preset->rounds;
  c.frames = preset->frames;
  c.warmup = preset->warmup;
  c.min_time_s = preset->min_time_s;
  c.cpus = preset->cpus;
  bool processes_given = false;

  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw InputError(a + ": missing value");
      return args[++i];
    };
    if (a == "--preset") value();
    else if (a == "--scene") c.scenes = parse_name_list(a, value());
    else if (a == "--variants") {
      c.variants.clear();
      for (const auto& name : parse_name_list(a, value())) {
        if (name == kApproximationsGroup) {
          for (const auto& v : approximations_group()) c.variants.push_back(v);
        } else {
          c.variants.push_back(name);
        }
      }
    }
    else if (a == "--triangles") c.triangles = parse_count_list(a, value()), c.triangles_given = true;
    else if (a == "--lights") c.lights = parse_count_list(a, value()), c.lights_given = true;
    else if (a == "--size") c.sizes = parse_size_list(a, value());
    else if (a == "--frames") c.frames = parse_count(a, value());
    else if (a == "--min-time") c.min_time_s = parse_number(a, value());
    else if (a == "--max-time") c.max_time_s = parse_number(a, value());
    else if (a == "--warmup") c.warmup = parse_count(a, value());
    else if (a == "--rounds") c.rounds = parse_count(a, value());
    else if (a == "--processes") c.processes = parse_count(a, value()), processes_given = true;
    else if (a == "--process") c.only_process = parse_count(a, value());
    else if (a == "--clock") c.clock = parse_clock_mode(value());
    else if (a == "--color-format") c.color_format = parse_color_format(value());
    else if (a == "--draw") {
      const std::string& d = value();
      c.draw = d == "auto" ? DrawChoice::Auto : parse_draw_path(d) == DrawPath::Arrays ? DrawChoice::Arrays : DrawChoice::Elements;
    } else if (a == "--backend") c.backend = parse_backend(value());
    else if (a == "--out") c.out_dir = value();
    else if (a == "--no-error") c.score = false;
    else if (a == "--no-timing") c.time = false;
    else if (a == "--no-camera-relative") c.camera_relative = false;
    else if (a == "--guards") {
      const std::string& g = value();
      if (g != "auto" && g != "all") throw InputError("--guards: unknown mode '" + g + "' (known: auto, all)");
      c.all_guards = g == "all";
    }
    else if (a == "--specialize") {
      c.specializations.clear();
      for (const auto& name : parse_name_list(a, value())) c.specializations.push_back(parse_specialization(name));
    } else if (a == "--lightmap-density") {
      c.lightmap_densities.clear();
      for (const auto& text : parse_name_list(a, value())) {
        const double d = parse_number(a, text);
        if (!(d >= 0.25 && d <= 1024))
          throw InputError("--lightmap-density: " + text + " is outside 0.25 to 1024 texels per world unit");
        c.lightmap_densities.push_back(d);
      }
    } else if (a == "--lightmap-format") {
      const std::string& f = value();
      if (f != "rgba16f" && f != "rgba32f") throw InputError("--lightmap-format: unknown format '" + f + "' (known: rgba16f, rgba32f)");
      c.lightmap_float32 = f == "rgba32f";
    } else if (a == "--no-program-cache") c.program_cache = false;
    else if (a == "--no-cull") c.cull_lights = false;
    else if (a == "--no-frustum-cull") c.frustum_cull = false;
    else if (a == "--quiet") c.quiet = true;
    else if (a == "--ref-spp") c.ref_spp = parse_count(a, value());
    else if (a == "--resume") c.resume = true;
    else if (a == "--cpus") c.cpus = value();
    else if (a == "--shard") {
      const std::string& v = value();
      const auto slash = v.find('/');
      if (slash == std::string::npos) throw InputError("--shard: '" + v + "': expected I/N, e.g. 2/4");
      c.shard_index = parse_count(a, v.substr(0, slash));
      c.shard_count = parse_count(a, v.substr(slash + 1));
      if (c.shard_count < 1 || c.shard_index < 1 || c.shard_index > c.shard_count)
        throw InputError("--shard: '" + v + "': needs 1 <= I <= N");
    } else if (a == "--ref-cache") {
      c.ref_cache_dir = value();
      if (c.ref_cache_dir == "none") c.ref_cache_dir.clear();
    } else throw InputError("run: unknown option '" + a + "' (see shadebench run --help)");
  }

  for (const auto& v : c.variants)
    if (!find_variant(v)) {
      std::string known;
      for (const auto& r : variant_registry()) known += " " + r.name;
      throw InputError("--variants: unknown variant '" + v + "' (known:" + known + ")");
    }
  for (size_t t : c.triangles)
    if (t < 2) throw InputError("--triangles: " + std::to_string(t) + " is below the minimum of 2");
  for (size_t l : c.lights)
    if (l < 1 || l > static_cast<size_t>(kMaxLights))
      throw InputError("--lights: " + std::to_string(l) + " is out of range [1, " + std::to_string(kMaxLights) + "]");
  auto in_range = [](const char* option, size_t v, size_t lo, size_t hi, const char* why) {
    if (v < lo || v > hi)
      throw InputError(std::string(option) + ": " + std::to_string(v) + " is out of range [" + std::to_string(lo) + ", " +
                       std::to_string(hi) + "]" + why);
  };
  in_range("--frames", c.frames, 1, c.max_frames, " (the frames a case may record in one process)");
  in_range("--rounds", c.rounds, 1, 100, "");
  in_range("--warmup", c.warmup, 0, 1000, "");
  if (c.max_time_s > 3600) throw InputError("--max-time: " + std::to_string(c.max_time_s) + " s is more than an hour a case");

  if (c.ref_spp < 1 || c.ref_spp > 16)
    throw InputError("--ref-spp: " + std::to_string(c.ref_spp) + " is out of range [1, 16] (N gives N x N samples)");
  if (c.min_time_s < 0) throw InputError("--min-time: must not be negative");
  if (c.max_time_s <= 0) throw InputError("--max-time: must be positive");
  if (!c.score && !c.time) throw InputError("--no-error and --no-timing together leave nothing to do");
  if (!c.time && !processes_given) c.processes = 1;  // a preset's processes measure frames
  if (c.processes < 1 || c.processes > 1000)
    throw InputError("--processes: " + std::to_string(c.processes) + " is out of range [1, 1000]");
  if (!c.time && c.processes > 1) throw InputError("--processes: " + std::to_string(c.processes) + " needs timed frames (not --no-timing)");
  if (c.only_process > c.processes || (c.only_process == 0 && std::find(args.begin(), args.end(), "--process") != args.end()))
    throw InputError("--process: " + std::to_string(c.only_process) + " is out of range [1, --processes " + std::to_string(c.processes) + "]");
  if ((c.resume || c.only_process) && c.out_dir.empty())
    throw InputError(std::string(c.resume ? "--resume" : "--process") + ": needs --out DIR, the run folder to continue");
  c.pinned_cpus = resolve_cpus(c.cpus, allowed_cpus());
  auto dedupe = [](auto& v) {  // duplicates in a list would make two identical cases: the first stays
    std::decay_t<decltype(v)> out;
    for (const auto& x : v)
      if (std::find(out.begin(), out.end(), x) == out.end()) out.push_back(x);
    v = out;
  };
  dedupe(c.scenes), dedupe(c.variants), dedupe(c.triangles), dedupe(c.lights), dedupe(c.sizes), dedupe(c.specializations), dedupe(c.lightmap_densities);
  return c;
}

}  // namespace shadebench
