#include "harness/cli/run_options.h"

#include <algorithm>
#include <set>

#include "harness/input_error.h"
#include "harness/timing/cpu_affinity.h"
#include "variants/variant.h"

namespace shadebench {
namespace {
struct Preset {
  const char* name;
  std::vector<std::string> scenes;
  std::vector<size_t> triangles, lights;
  std::vector<Size> sizes;
  size_t rounds;
  DrawChoice draw;
  size_t frames = 20;  // measured frames per case over all rounds, at least
  size_t processes = 1;
  const char* cpus = "all";
};
// design.md, Command line: quick = 24 cases, default = 48, ci = quick with more rounds, full = default
// over every built-in scene. ci pins the draw path: a gate compares like with like, and the auto probe,
// however long, still picks different paths in two runs of one build where they are close (measured:
// 1-2 of 24 cases a run), which `compare` then sees as a change of 10-70%. ci measures its rounds in
// 3 processes of 5: between two runs of one build in one machine state a case's median moved by 0.4-4%
// (up to 10% in one run of 40), about 2.7x the spread its own rounds predict, so one process's draw
// must not decide a whole side of a comparison. ci runs on one CPU (--cpus last): measured over 16
// runs here, a process on one core sees crisp speed states (calibration 2.5 or 3.5 ms, each within
// 2%), between which the cases moved by c^0.77 to c^1.17; spread over both cores, by c^0.26 to c^1.43.
const std::vector<Preset>& presets() {
  static const std::vector<Preset> p = {
      {"quick", {"spheres"}, {1000, 10000, 100000}, {1, 8}, {{640, 360}}, 3, DrawChoice::Auto},
      {"default", {"spheres"}, {1000, 10000, 100000, 1000000}, {1, 8, 64}, {{1280, 720}}, 3, DrawChoice::Auto},
      {"ci", {"spheres"}, {1000, 10000, 100000}, {1, 8}, {{640, 360}}, 15, DrawChoice::Elements, 45, 3, "last"},
      {"full", {"spheres", "bunny"}, {1000, 10000, 100000, 1000000}, {1, 8, 64}, {{1280, 720}}, 3, DrawChoice::Auto},
  };
  return p;
}
}  // namespace

std::string to_string(DrawChoice c) {
  return c == DrawChoice::Arrays ? "arrays" : c == DrawChoice::Elements ? "elements" : "auto";
}

std::string run_usage() {
  return R"(usage: shadebench run [options]
Renders every case (scene x triangles x lights x size x variant) headless, times it in interleaved
rounds, renders its scored frame, and writes a run folder (results.csv, frames.csv, meta.json, images/).
  --preset NAME        quick (24 cases), default (48), ci (quick, 15 rounds, --frames 45,
                       --draw elements, --processes 3, --cpus last), full (default, every scene)
  --scene LIST         built-in scene names (spheres, bunny), scene files (.json) or OBJ files
  --variants LIST      simple,vertex,pixel,lightmap (default: all)
  --triangles LIST     total triangles, e.g. 1e3,1e4 or 1e3..1e6x10
  --lights LIST        point lights, 1 to 1024, e.g. 1,8,64 or 1..1024x4
  --size LIST          WIDTHxHEIGHT, e.g. 640x360,1280x720
  --frames N           measured frames per case over all rounds, at least (default 20)
  --min-time S         measured seconds per case over all rounds, at least (default 0.5)
  --max-time S         cap on measured seconds per case (default 10)
  --warmup N           unmeasured frames per case and round (default 3)
  --rounds N           interleaved rounds (default 3)
  --processes N        measure the rounds in N fresh processes in turn, rounds/N each (default 1;
                       ci: 3), so that one process's memory layout and thread placement do not
                       shift the whole run
  --stop-after-round R measure rounds up to R only, then stop (--resume continues; what each
                       process of --processes and scripts/ab_compare.sh run)
  --cpus LIST          the CPUs to run on: all (default), last (the highest-numbered one this
                       process may use; ci) or a list such as 1 or 0,2-3. llvmpipe sizes its
                       threads by them (one CPU: none, it rasterises in the calling thread). One
                       core gives one speed state at a time on a shared machine
  --clock MODE         auto (timer queries on real GPUs, wall clock on software rasterisers), wall, gpu
  --color-format F     timed target: rgba8 (default), rgba16f, rgba32f
  --draw PATH          auto (default: per case, the faster in a short interleaved probe), arrays
                       (unindexed) or elements (indexed); the draw_path column says which ran
  --backend B          egl (default, no display), osmesa, glfw (needs an X display)
  --out DIR            run folder (default results/<UTC time>-<id>)
  --ref-spp N          reference supersampling: N x N stratified samples per pixel (default 1)
  --ref-cache DIR      where references are cached by content hash (default results/.cache/reference;
                       none: no disk cache)
  --no-error           skip the reference and the image metrics (the scored frame is still saved)
  --shard I/N          run a deterministic 1/N of the cases (index % N == I - 1); join with merge
  --resume             continue the interrupted run in --out DIR (same configuration): finished
                       cases and rounds are kept, only what is missing runs
  --no-timing          skip the timed frames
  --quiet              no progress line
Lists are comma-separated; explicit options override the preset's values.
)";
}

RunOptions parse_run_options(const std::vector<std::string>& args) {
  RunOptions o;
  bool processes_given = false;
  // First pass: the preset, whose values the other options override.
  for (size_t i = 0; i < args.size(); ++i)
    if (args[i] == "--preset") {
      if (i + 1 >= args.size()) throw InputError("--preset: missing value");
      o.preset = args[i + 1];
    }
  const Preset* preset = nullptr;
  for (const auto& p : presets())
    if (o.preset == p.name) preset = &p;
  if (!preset) throw InputError("--preset: unknown preset '" + o.preset + "' (known: quick, default, ci, full)");
  o.scenes = preset->scenes;
  o.triangles = preset->triangles;
  o.lights = preset->lights;
  o.sizes = preset->sizes;
  o.rounds = preset->rounds;
  o.draw_choice = preset->draw;
  o.frames = preset->frames;
  o.processes = preset->processes;
  o.cpus = preset->cpus;
  for (const auto& v : variant_registry()) o.variants.push_back(v.name);

  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw InputError(a + ": missing value");
      return args[++i];
    };
    if (a == "--preset") value();
    else if (a == "--scene") o.scenes = parse_name_list(a, value());
    else if (a == "--variants") o.variants = parse_name_list(a, value());
    else if (a == "--triangles") o.triangles = parse_count_list(a, value()), o.triangles_given = true;
    else if (a == "--lights") o.lights = parse_count_list(a, value());
    else if (a == "--size") o.sizes = parse_size_list(a, value());
    else if (a == "--frames") o.frames = parse_count(a, value());
    else if (a == "--min-time") o.min_time_s = parse_number(a, value());
    else if (a == "--max-time") o.max_time_s = parse_number(a, value());
    else if (a == "--warmup") o.warmup_frames = parse_count(a, value());
    else if (a == "--rounds") o.rounds = parse_count(a, value());
    else if (a == "--clock") o.clock = parse_clock_mode(value());
    else if (a == "--color-format") o.color_format = parse_color_format(value());
    else if (a == "--draw") {
      const std::string& d = value();
      if (d == "auto") o.draw_choice = DrawChoice::Auto;
      else o.draw_choice = parse_draw_path(d) == DrawPath::Arrays ? DrawChoice::Arrays : DrawChoice::Elements;
    }
    else if (a == "--backend") o.backend = parse_backend(value());
    else if (a == "--out") o.out_dir = value();
    else if (a == "--no-error") o.no_error = true;
    else if (a == "--no-timing") o.no_timing = true;
    else if (a == "--quiet") o.quiet = true;
    else if (a == "--ref-spp") o.ref_spp = parse_count(a, value());
    else if (a == "--resume") o.resume = true;
    else if (a == "--processes") o.processes = parse_count(a, value()), processes_given = true;
    else if (a == "--stop-after-round") o.stop_after_round = parse_count(a, value());
    else if (a == "--cpus") o.cpus = value();
    else if (a == "--shard") {
      const std::string& v = value();
      auto slash = v.find('/');
      if (slash == std::string::npos) throw InputError("--shard: '" + v + "': expected I/N, e.g. 2/4");
      o.shard_index = parse_count(a, v.substr(0, slash));
      o.shard_count = parse_count(a, v.substr(slash + 1));
      if (o.shard_count < 1 || o.shard_index < 1 || o.shard_index > o.shard_count)
        throw InputError("--shard: '" + v + "': needs 1 <= I <= N");
    }
    else if (a == "--ref-cache") {
      o.ref_cache_dir = value();
      if (o.ref_cache_dir == "none") o.ref_cache_dir.clear();
    }
    else throw InputError("run: unknown option '" + a + "' (see shadebench run --help)");
  }

  for (const auto& v : o.variants)
    if (!find_variant(v)) {
      std::string known;
      for (const auto& r : variant_registry()) known += " " + r.name;
      throw InputError("--variants: unknown variant '" + v + "' (known:" + known + ")");
    }
  for (size_t t : o.triangles)
    if (t < 2) throw InputError("--triangles: " + std::to_string(t) + " is below the minimum of 2");
  for (size_t l : o.lights)
    if (l < 1 || l > 1024) throw InputError("--lights: " + std::to_string(l) + " is out of range [1, 1024]");
  if (o.frames < 1) throw InputError("--frames: must be at least 1");
  if (o.ref_spp < 1 || o.ref_spp > 16)
    throw InputError("--ref-spp: " + std::to_string(o.ref_spp) + " is out of range [1, 16] (N gives N x N samples)");
  if (o.rounds < 1) throw InputError("--rounds: must be at least 1");
  if (o.min_time_s < 0) throw InputError("--min-time: must not be negative");
  if (o.max_time_s <= 0) throw InputError("--max-time: must be positive");
  if (o.no_error && o.no_timing) throw InputError("--no-error and --no-timing together leave nothing to do");
  if (o.resume && o.out_dir.empty()) throw InputError("--resume: needs --out DIR, the folder of the interrupted run");
  // A preset's processes follow the explicit options: fewer rounds, or no timed rounds at all.
  if (!processes_given) o.processes = o.no_timing ? 1 : std::min(o.processes, o.rounds);
  if (o.processes < 1 || o.processes > o.rounds)
    throw InputError("--processes: " + std::to_string(o.processes) + " is out of range [1, rounds = " + std::to_string(o.rounds) + "]");
  if (o.processes > 1 && o.no_timing) throw InputError("--processes: " + std::to_string(o.processes) + " needs timed rounds (not --no-timing)");
  if (o.stop_after_round > o.rounds)
    throw InputError("--stop-after-round: " + std::to_string(o.stop_after_round) + " is past --rounds " + std::to_string(o.rounds));
  o.pinned_cpus = resolve_cpus(o.cpus, allowed_cpus());
  // Duplicates in a list would make two identical cases; drop them, keeping the first.
  auto dedupe = [](auto& v) {
    std::vector<std::decay_t<decltype(v[0])>> out;
    for (const auto& x : v) {
      bool seen = false;
      for (const auto& y : out) seen = seen || x == y;
      if (!seen) out.push_back(x);
    }
    v = out;
  };
  dedupe(o.scenes), dedupe(o.variants), dedupe(o.triangles), dedupe(o.lights), dedupe(o.sizes);
  return o;
}

nlohmann::json RunOptions::to_json() const {
  nlohmann::json sizes_json = nlohmann::json::array();
  for (const auto& s : sizes) sizes_json.push_back(std::to_string(s.width) + "x" + std::to_string(s.height));
  return {{"preset", preset}, {"scenes", scenes}, {"variants", variants}, {"triangles", triangles}, {"triangles_given", triangles_given},
          {"lights", lights}, {"sizes", sizes_json}, {"frames", frames}, {"min_time_s", min_time_s},
          {"max_time_s", max_time_s}, {"max_frames", max_frames}, {"warmup_frames", warmup_frames},
          {"rounds", rounds}, {"processes", processes}, {"cpus", cpus},
          {"clock", clock == ClockMode::Auto ? "auto" : clock == ClockMode::Wall ? "wall" : "gpu"},
          {"color_format", to_string(color_format)}, {"backend", to_string(backend)},
          {"draw_path", to_string(draw_choice)}, {"out_dir", out_dir}, {"no_error", no_error},
          {"no_timing", no_timing}, {"ref_spp", ref_spp}, {"ref_cache", ref_cache_dir},
          {"shard", std::to_string(shard_index) + "/" + std::to_string(shard_count)}};
}

}  // namespace shadebench
