#pragma once
// The resolved configuration of `shadebench run`: a preset's values, overridden by explicit options.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/cli/parse.h"
#include "harness/gl/context.h"
#include "harness/gl/gpu_scene.h"
#include "harness/gl/render_target.h"
#include "harness/timing/frame_clock.h"

namespace shadebench {

// The draw path of the timed frames: one for all cases, or chosen per case by a short probe.
enum class DrawChoice { Arrays, Elements, Auto };
std::string to_string(DrawChoice c);

struct RunOptions {
  std::string preset = "default";
  std::vector<std::string> scenes = {"spheres"};
  std::vector<std::string> variants;
  std::vector<size_t> triangles;
  bool triangles_given = false;    // false: mesh scenes use their file's own triangle count
  std::vector<size_t> lights;
  std::vector<Size> sizes;
  size_t frames = 20;        // measured frames per case, over all rounds (at least)
  double min_time_s = 0.5;   // measured time per case, over all rounds (at least)
  double max_time_s = 10.0;  // cap per case: stop adding frames past this
  size_t max_frames = 20000; // cap per case
  size_t warmup_frames = 3;  // per case and round, not measured
  size_t rounds = 3;
  ClockMode clock = ClockMode::Auto;
  ColorFormat color_format = ColorFormat::Rgba8;
  Backend backend = Backend::Egl;
  DrawChoice draw_choice = DrawChoice::Auto;
  std::string out_dir;       // empty: results/<UTC timestamp>-<short id>
  bool no_error = false, no_timing = false, quiet = false;
  size_t shard_index = 1, shard_count = 1;  // --shard I/N: run the cases with index % N == I - 1
  bool resume = false;                      // continue the interrupted run in --out
  // --processes N: the rounds are measured by N fresh processes in turn (each continues the run
  // folder), so that what one process draws by chance (memory layout, thread placement) is averaged
  // over N draws instead of shifting a whole run.
  size_t processes = 1;
  // --cpus: "all", "last" or a list (cpu_affinity.h); pinned_cpus is what it resolved to here (empty:
  // the mask is left alone).
  std::string cpus = "all";
  std::vector<int> pinned_cpus;
  size_t stop_after_round = 0;  // --stop-after-round R (each of those processes gets one): 0 = all
  size_t ref_spp = 1;                                 // N x N stratified samples per reference pixel
  std::string ref_cache_dir = "results/.cache/reference";  // "" (--ref-cache none): no disk cache
  std::vector<std::string> command_line;
  nlohmann::json to_json() const;
};

// Parses `shadebench run` arguments (after "run"). Throws InputError.
RunOptions parse_run_options(const std::vector<std::string>& args);
std::string run_usage();

}  // namespace shadebench
