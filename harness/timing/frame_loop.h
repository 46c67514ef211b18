#pragma once
// The timed loop of design.md (Timing): warm-up frames, then measured frames, each one clear + draw +
// glFinish on a steady clock (and a GL timer query around it where the gpu clock is in use).
#include <chrono>
#include <functional>

#include "harness/gl/render_target.h"
#include "harness/output/results.h"
#include "harness/timing/frame_clock.h"

namespace shadebench {

struct RoundBudget {  // the case's running totals must reach these by the end of this round
  size_t frames_at_least = 0;
  double ms_at_least = 0.0;
  size_t frames_cap = 0;  // never more frames than this in total
  double ms_cap = 0.0;    // stop once the case has measured this much in total
  size_t warmup = 0;
  // Every round measures at least this many frames, even when earlier rounds already met the totals
  // (a slow frame can overshoot a round's share): per-round medians are compare's samples.
  size_t frames_this_round_at_least = 1;
};

struct CaseTiming {
  std::vector<FrameSample> frames;  // the case's record, appended to
  std::vector<double> gpu_ms;
  double measured_ms = 0.0;         // wall-clock total of the measured frames (for budgets)
  uint32_t next_frame = 0;          // animation frame index, continues across rounds
};

// frames.csv's t_s: seconds from the mark (the runner sets it before the first timed round) to `t`.
void mark_run_start();
double seconds_since_start(std::chrono::steady_clock::time_point t);

// Runs one round of one case into `target`; `draw(frame_index)` issues the frame's draws.
void measure_round(const RenderTarget& target, const std::function<void(int)>& draw, ClockKind clock,
                   const RoundBudget& budget, uint32_t round, CaseTiming& timing);

}  // namespace shadebench
