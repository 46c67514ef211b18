#include "harness/output/results.h"

#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include "harness/timing/stats.h"

namespace shadebench {

const std::vector<std::string>& results_columns() {
  static const std::vector<std::string> columns = {
      "case", "scene", "triangles", "lights", "variant", "width", "height", "backend", "renderer", "clock",
      "color_format", "frames", "frame_ms_median", "frame_ms_mean", "frame_ms_p95", "frame_ms_p99",
      "frame_ms_min", "frame_ms_max", "frame_ms_stddev", "frame_ms_cv", "frame_ms_ci_lo", "frame_ms_ci_hi",
      "outliers", "gpu_ms_median", "compile_ms", "upload_ms", "bake_ms", "texture_bytes", "geometry_bytes",
      "lights_shaded_avg", "coverage", "rmse", "psnr_db", "mae", "ssim", "flip_mean", "max_abs_err",
      "max_abs_err_x", "max_abs_err_y", "interior_rmse", "interior_psnr_db", "coverage_mismatch_pixels",
      "nan_pixels", "inf_pixels", "status", "note",
      // shadebench's additions
      "draw_path", "requested_triangles", "rounds_measured", "frame_ms_ci_coverage", "interior_pixels",
      "ref_spp", "reference_ms", "reference_cached"};
  return columns;
}

namespace {
std::string num(double v) { return format_number(v); }
template <class T>
std::string opt(const std::optional<T>& v) {
  if (!v) return "";
  if constexpr (std::is_floating_point_v<T>) return format_number(*v);
  else return std::to_string(*v);
}
}  // namespace

CsvTable results_table(const std::vector<CaseRecord>& records) {
  CsvTable t;
  t.header = results_columns();
  for (const auto& r : records) {
    if (!r.verbatim_row.empty()) {
      t.rows.push_back(r.verbatim_row);
      continue;
    }
    std::map<std::string, std::string> cell = {
        {"case", r.id}, {"scene", r.scene}, {"triangles", std::to_string(r.triangles)},
        {"lights", std::to_string(r.lights)}, {"variant", r.variant}, {"width", std::to_string(r.width)},
        {"height", std::to_string(r.height)}, {"backend", r.backend}, {"renderer", r.renderer},
        {"clock", r.frames.empty() ? "" : r.clock}, {"color_format", r.color_format},
        {"frames", std::to_string(r.frames.size())}, {"compile_ms", opt(r.compile_ms)},
        {"upload_ms", opt(r.upload_ms)}, {"bake_ms", opt(r.bake_ms)}, {"texture_bytes", opt(r.texture_bytes)},
        {"geometry_bytes", opt(r.geometry_bytes)}, {"lights_shaded_avg", opt(r.lights_shaded_avg)},
        {"coverage", opt(r.coverage)}, {"nan_pixels", opt(r.nan_pixels)}, {"inf_pixels", opt(r.inf_pixels)},
        {"status", r.status}, {"note", r.note}, {"draw_path", r.draw_path},
        {"requested_triangles", std::to_string(r.requested_triangles)}};
    if (!r.frames.empty()) {
      std::vector<double> ms;
      ms.reserve(r.frames.size());
      uint32_t rounds = 0;
      for (const auto& f : r.frames) ms.push_back(f.ms), rounds = std::max(rounds, f.round);
      Summary s = summarize(ms);
      cell["frame_ms_median"] = num(s.median);
      cell["frame_ms_mean"] = num(s.mean);
      cell["frame_ms_p95"] = num(s.p95);
      cell["frame_ms_p99"] = num(s.p99);
      cell["frame_ms_min"] = num(s.min);
      cell["frame_ms_max"] = num(s.max);
      cell["frame_ms_stddev"] = num(s.stddev);
      cell["frame_ms_cv"] = num(s.cv);
      if (s.ci_coverage > 0) {
        cell["frame_ms_ci_lo"] = num(s.ci_lo);
        cell["frame_ms_ci_hi"] = num(s.ci_hi);
        cell["frame_ms_ci_coverage"] = num(s.ci_coverage);
      }
      cell["outliers"] = std::to_string(s.outliers);
      cell["rounds_measured"] = std::to_string(rounds);
    }
    if (!r.gpu_ms.empty()) cell["gpu_ms_median"] = num(summarize(r.gpu_ms).median);
    if (r.error) {
      const ErrorMetrics& e = *r.error;
      cell["rmse"] = num(e.rmse);
      cell["psnr_db"] = num(e.psnr_db);
      cell["mae"] = num(e.mae);
      cell["ssim"] = num(e.ssim);
      cell["flip_mean"] = num(e.flip_mean);
      cell["max_abs_err"] = num(e.max_abs_err);
      cell["max_abs_err_x"] = std::to_string(e.max_abs_err_x);
      cell["max_abs_err_y"] = std::to_string(e.max_abs_err_y);
      if (e.interior_pixels > 0) {
        cell["interior_rmse"] = num(e.interior_rmse);
        cell["interior_psnr_db"] = num(e.interior_psnr_db);
      }
      cell["interior_pixels"] = std::to_string(e.interior_pixels);
      cell["coverage_mismatch_pixels"] = std::to_string(e.coverage_mismatch_pixels);
      cell["ref_spp"] = std::to_string(r.ref_spp);
    }
    if (r.reference_ms) cell["reference_ms"] = num(*r.reference_ms);
    if (r.reference_cached) cell["reference_cached"] = *r.reference_cached ? "1" : "0";
    if (!r.kept_row.empty()) {
      static const std::set<std::string> from_frames = {
          "clock", "frames", "frame_ms_median", "frame_ms_mean", "frame_ms_p95", "frame_ms_p99", "frame_ms_min",
          "frame_ms_max", "frame_ms_stddev", "frame_ms_cv", "frame_ms_ci_lo", "frame_ms_ci_hi", "frame_ms_ci_coverage",
          "outliers", "rounds_measured", "gpu_ms_median", "status", "note"};
      for (size_t i = 0; i < t.header.size() && i < r.kept_row.size(); ++i)
        if (!from_frames.count(t.header[i])) cell[t.header[i]] = r.kept_row[i];
    }
    std::vector<std::string> row;
    for (const auto& c : t.header) row.push_back(cell.count(c) ? cell[c] : "");
    t.rows.push_back(std::move(row));
  }
  return t;
}

CsvTable frames_table(const std::vector<CaseRecord>& records) {
  CsvTable t;
  t.header = {"case", "round", "frame", "ms", "cpu_ms", "t_s"};
  auto maybe = [](double v) { return std::isfinite(v) ? num(v) : std::string(); };
  for (const auto& r : records)
    for (const auto& f : r.frames)
      t.rows.push_back({r.id, std::to_string(f.round), std::to_string(f.frame), num(f.ms), maybe(f.cpu_ms), maybe(f.t_s)});
  return t;
}

}  // namespace shadebench
