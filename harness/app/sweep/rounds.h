#pragma once
// The timed rounds of one process: each round opens with a short burst of the calibration workload,
// then gives every active case in turn its warm-up frames and its share of the process's frames, so
// that the machine's drift within the process spreads over all cases.
#include <functional>
#include <string>
#include <vector>

#include "harness/app/records/case_result.h"
#include "harness/app/sweep/case_setup.h"
#include "harness/app/sweep/config.h"
#include "harness/gl/calibration.h"

namespace shadebench {

struct TimedCase {
  const PlannedCase* plan = nullptr;
  PreparedCase* prepared = nullptr;
  CaseResult* result = nullptr;                // becomes `failed` when its frames fail
  std::vector<FrameRecord>* frames = nullptr;  // the case's frames in the run folder, appended to
};

constexpr size_t kCalibrationFrames = 3;  // per round, after one warm-up frame

// Measures rounds 1..config.rounds of process `process`; `progress` names each step before it starts.
void run_rounds(uint32_t process, const SweepConfig& config, ClockKind clock, const RenderTargets& targets, const Calibration& calibration,
                std::vector<TimedCase>& cases, std::vector<FrameRecord>& calibration_frames,
                const std::function<void(const std::string&)>& progress);

// Whether a case measured fewer frames in some process than --frames asked for (its --max-time cap).
std::string capped_note(const std::vector<FrameRecord>& frames, const SweepConfig& config);

}  // namespace shadebench
