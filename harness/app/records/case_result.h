#pragma once
// A run folder's records, typed: one CaseResult per case (a row of results.csv) and one FrameRecord per
// measured frame (frames.csv, and calibration.csv for the calibration workload). Cells that do not
// apply stay empty (std::nullopt).
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "harness/core/metrics/image_metrics.h"

namespace shadebench {

enum class CaseStatus { Ok, Skipped, Failed };
std::string to_string(CaseStatus s);

struct FrameRecord {
  uint32_t process = 1;  // which process of the run measured it (1-based)
  uint32_t round = 1;    // the round within that process
  uint32_t frame = 0;    // the frame's number among the case's measured frames in this process
  double ms = 0;         // on the run's clock
  // The whole process's CPU time in the frame (the driver's threads too): the work done, which other
  // tenants of the machine do not stretch. NaN where unknown.
  double cpu_ms = std::numeric_limits<double>::quiet_NaN();
  double t_s = std::numeric_limits<double>::quiet_NaN();  // its start, in seconds since the process's first timed round
};

struct CaseResult {
  // The configuration.
  std::string id, scene, variant, backend, renderer, clock, color_format, draw_path;
  std::string scene_file;  // the resolved scene, relative to the run folder (scenes/NAME-tT-lL.json)
  size_t triangles = 0, requested_triangles = 0, lights = 0;
  int width = 0, height = 0;
  // What the case cost before its first frame.
  std::optional<double> compile_ms, upload_ms, bake_ms;
  std::string bake_cache;  // hit or miss where a lightmap was baked (bake_ms is the load time on a hit)
  std::optional<size_t> texture_bytes, geometry_bytes;
  std::optional<double> lightmap_density;   // texels per world unit, where the variant bakes
  std::optional<double> atlas_utilization;  // covered texels over the atlas's texels
  std::optional<size_t> lightmap_texels;    // the atlas's texels, all pages
  std::optional<double> lights_shaded_avg;
  std::string guards;          // the trap guards compiled in, ';'-separated (docs/design.md, Conventions)
  std::string specialization;  // uniform, constant or n/a (docs/design.md, Specialisation)
  // The scored frame: its census (before any clamp) and its error against the reference.
  std::optional<double> coverage;
  std::optional<size_t> nan_pixels, inf_pixels;
  std::optional<ErrorMetrics> error;
  // An approximation against its exact sibling's scored frame in the same run (docs/design.md,
  // Approximations): interior shares that differ from it, and whose error grew, by more than 1/255.
  std::optional<double> sibling_differ_share, sibling_error_grew_share;
  std::string sibling_case;  // an approximation's exact sibling's case id, when the run has that case
  // Its frame time against the sibling's (compare/sibling_timing.h): the ratio, its 95% interval (empty
  // where the processes are too few for one) and the processes that measured both.
  std::optional<double> sibling_time_ratio, sibling_time_ratio_lo, sibling_time_ratio_hi;
  std::optional<size_t> sibling_time_processes;
  size_t ref_spp = 0;
  std::optional<double> reference_ms;
  std::optional<bool> reference_cached;
  CaseStatus status = CaseStatus::Ok;
  std::string note;
};

}  // namespace shadebench
