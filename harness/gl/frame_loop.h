#pragma once
// The timed loop: warm-up frames, then measured frames, each one clear + draw + glFinish on a steady
// clock, with the process's CPU time over the same frame beside it and a GL timer query around it
// where the gpu clock runs (frame_clock.h).
#include <chrono>
#include <functional>
#include <vector>

#include "harness/gl/frame_clock.h"
#include "harness/gl/render_target.h"

namespace shadebench {

struct FrameTime {
  double ms = 0;       // on the chosen clock
  double cpu_ms = 0;   // the whole process's CPU time in the frame (the driver's threads too); NaN if unknown
  double start_s = 0;  // when the frame started, in seconds since the caller's epoch
};

// One call's frames: at least `frames_at_least` and `ms_at_least` of wall time, never more than
// `frames_cap` frames or `ms_cap` ms (the caps win).
struct FrameBudget {
  size_t warmup = 0;
  size_t frames_at_least = 1;
  double ms_at_least = 0.0;
  size_t frames_cap = 1;
  double ms_cap = 1e18;
};

// Draws `draw(frame_index)` into `target` (frame_index continues from `next_frame`, which it advances),
// appending the measured frames to `out`. Returns the wall-clock ms the measured frames took.
double measure_frames(const RenderTarget& target, const std::function<void(int)>& draw, ClockKind clock, const FrameBudget& budget,
                      uint32_t& next_frame, std::vector<FrameTime>& out, std::chrono::steady_clock::time_point epoch);

}  // namespace shadebench
