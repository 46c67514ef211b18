#pragma once
// The rows of results.csv (design.md, Output) and frames.csv. One CaseRecord per case; cells that do
// not apply stay empty.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "harness/metrics/image_metrics.h"
#include "harness/output/csv.h"

namespace shadebench {

// Column order of results.csv: design.md's list, then shadebench's additions.
const std::vector<std::string>& results_columns();

struct FrameSample {
  uint32_t round, frame;  // frame: index within the case, over all rounds
  double ms;
  // The process's CPU time over the same frame (all threads, llvmpipe's rasteriser threads included):
  // the work done, not the time other tenants kept the cores. NaN where unknown (older runs).
  double cpu_ms = std::numeric_limits<double>::quiet_NaN();
  double t_s = std::numeric_limits<double>::quiet_NaN();  // frame start, seconds since the process's first timed round
};

struct CaseRecord {
  std::string id, scene, variant, backend, renderer, clock, color_format, draw_path;
  size_t triangles = 0, requested_triangles = 0, lights = 0;
  int width = 0, height = 0;
  std::vector<FrameSample> frames;        // measured frames, all rounds
  std::vector<double> gpu_ms;             // timer-query results where the gpu clock ran
  std::optional<double> compile_ms, upload_ms, bake_ms;
  std::optional<size_t> texture_bytes, geometry_bytes;
  std::optional<double> lights_shaded_avg, coverage;
  std::optional<size_t> nan_pixels, inf_pixels;
  std::optional<ErrorMetrics> error;       // against the reference
  std::optional<double> reference_ms;      // rendering (or loading) the reference
  std::optional<bool> reference_cached;
  size_t ref_spp = 0;
  std::string status = "ok", note;
  std::vector<std::string> verbatim_row;  // a finished case kept from an interrupted run (--resume)
  // A case continued from an earlier process: its row's set-up and scoring columns are kept, the
  // timing columns (and status, note) come from this record.
  std::vector<std::string> kept_row;
};

CsvTable results_table(const std::vector<CaseRecord>& records);
CsvTable frames_table(const std::vector<CaseRecord>& records);

}  // namespace shadebench
