#include "harness/sweep/calibration_rows.h"

#include <algorithm>
#include <cstdlib>

namespace shadebench {

PlannedCase calibration_case(CalibrationRow row, const Calibration& calibration, Size size) {
  const size_t triangles = row == CalibrationRow::Light   ? calibration.triangles()
                           : row == CalibrationRow::Dense ? calibration.dense_triangles()
                                                          : calibration.texture().triangles();
  const char* id = row == CalibrationRow::Light ? "calibration" : row == CalibrationRow::Dense ? "calibration-dense" : "calibration-texture";
  return PlannedCase{0, triangles, triangles, 0, size, "calibration", id};
}

void describe_calibration(CalibrationRow row, const Calibration& calibration, CaseRecord& record) {
  const TextureWorkload& tex = calibration.texture();
  record.scene = "calibration";
  record.draw_path = row == CalibrationRow::Light ? "arrays" : "elements";
  record.compile_ms = row == CalibrationRow::Texture ? tex.compile_ms() : calibration.compile_ms();
  record.upload_ms = row == CalibrationRow::Light   ? calibration.upload_ms()
                     : row == CalibrationRow::Dense ? calibration.dense_upload_ms()
                                                    : tex.upload_ms();
  if (row == CalibrationRow::Texture) record.texture_bytes = tex.texture_bytes();
}

bool has_own_texture(const CaseRecord& record) {
  if (record.texture_bytes) return *record.texture_bytes > 0;
  if (record.kept_row.empty()) return false;
  const auto& cols = results_columns();
  const std::string& bytes = record.kept_row[std::find(cols.begin(), cols.end(), "texture_bytes") - cols.begin()];
  return std::strtod(bytes.c_str(), nullptr) > 0;
}

}  // namespace shadebench
