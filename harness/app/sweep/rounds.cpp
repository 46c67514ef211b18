#include "harness/app/sweep/rounds.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "harness/gl/frame_loop.h"
#include "harness/gl/gl_info.h"

namespace shadebench {
namespace {
struct Progress {  // one case's totals in this process
  size_t frames = 0;
  double ms = 0;
  uint32_t next_frame = 0;  // animation frame index: warm-up frames count too
};

// This round's frames: enough that the process's totals reach round / rounds of --frames and
// --min-time, at least one share of --frames, and never past the caps' share.
FrameBudget round_budget(const SweepConfig& c, size_t round, const Progress& done) {
  const double share = static_cast<double>(round) / static_cast<double>(c.rounds);
  const size_t frames_target = static_cast<size_t>(std::ceil(static_cast<double>(c.frames) * share - 1e-9));
  FrameBudget b;
  b.warmup = c.warmup;
  b.frames_at_least = std::max<size_t>({frames_target > done.frames ? frames_target - done.frames : 0, c.frames / c.rounds, 1});
  b.ms_at_least = std::max(0.0, c.min_time_s * 1000.0 * share - done.ms);
  const size_t frames_cap = static_cast<size_t>(static_cast<double>(c.max_frames) * share);
  b.frames_cap = std::max(b.frames_at_least, frames_cap > done.frames ? frames_cap - done.frames : 0);
  b.ms_cap = c.max_time_s * 1000.0 * share - done.ms;
  return b;
}
}  // namespace

void run_rounds(uint32_t process, const SweepConfig& config, ClockKind clock, const RenderTargets& targets, const Calibration& calibration,
                std::vector<TimedCase>& cases, std::vector<FrameRecord>& calibration_frames,
                const std::function<void(const std::string&)>& progress) {
  const auto epoch = std::chrono::steady_clock::now();
  std::vector<Progress> done(cases.size());
  uint32_t calibration_next = 0, calibration_measured = 0;
  std::vector<FrameTime> times;
  for (size_t round = 1; round <= config.rounds; ++round) {
    times.clear();
    const FrameBudget burst{1, kCalibrationFrames, 0.0, kCalibrationFrames, 1e18};
    measure_frames(
        targets.any_timed(), [&](int) { calibration.draw(); }, clock, burst, calibration_next, times, epoch);
    for (const FrameTime& t : times)
      calibration_frames.push_back({process, static_cast<uint32_t>(round), calibration_measured++, t.ms, t.cpu_ms, t.start_s});
    for (size_t i = 0; i < cases.size(); ++i) {
      TimedCase& tc = cases[i];
      progress("round " + std::to_string(round) + "/" + std::to_string(config.rounds) + " " + tc.plan->id);
      if (tc.result->status != CaseStatus::Ok) continue;
      try {
        times.clear();
        const FrameBudget b = round_budget(config, round, done[i]);
        Variant* v = tc.prepared->variant.get();
        done[i].ms += measure_frames(
            targets.timed(tc.plan->size), [v](int f) { v->draw(Pass::Timed, f); }, clock, b, done[i].next_frame, times, epoch);
        for (const FrameTime& t : times)
          tc.frames->push_back({process, static_cast<uint32_t>(round), static_cast<uint32_t>(done[i].frames++), t.ms, t.cpu_ms, t.start_s});
        const std::string err = gl_errors();
        if (!err.empty()) throw std::runtime_error("GL error during timed frames: " + err);
      } catch (const std::exception& e) {
        tc.result->status = CaseStatus::Failed;
        tc.result->note = e.what();
      }
    }
  }
}

std::string capped_note(const std::vector<FrameRecord>& frames, const SweepConfig& config) {
  std::map<uint32_t, size_t> per_process;
  for (const auto& f : frames) ++per_process[f.process];
  size_t fewest = config.frames;
  for (const auto& [p, n] : per_process) fewest = std::min(fewest, n);
  if (per_process.empty() || fewest >= config.frames) return "";
  return "measured " + std::to_string(fewest) + " of " + std::to_string(config.frames) + " frames in a process: capped by --max-time";
}

}  // namespace shadebench
