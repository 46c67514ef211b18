#pragma once
// What the results rows of the three calibrations say (harness/calibration), apart from their frames:
// the case each stands for, and which cases get the texture calibration's burst.
#include "harness/calibration/calibration.h"
#include "harness/output/results.h"
#include "harness/sweep/case_plan.h"

namespace shadebench {

enum class CalibrationRow { Light, Dense, Texture };

// The planned case a calibration row stands for: scene and variant `calibration`, its id and triangles.
PlannedCase calibration_case(CalibrationRow row, const Calibration& calibration, Size size);

// Fills what `record` (the run's common fields, from calibration_case) lacks for that row: the scene,
// the draw path, the compile and upload times and the texture's bytes.
void describe_calibration(CalibrationRow row, const Calibration& calibration, CaseRecord& record);

// Whether a case samples a texture of its own (texture_bytes > 0), as set up in this process or kept
// from the process that set it up (--processes, --resume): those get the texture calibration's burst.
bool has_own_texture(const CaseRecord& record);

}  // namespace shadebench
