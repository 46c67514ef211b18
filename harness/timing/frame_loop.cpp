#include "harness/timing/frame_loop.h"

#include <chrono>
#include <ctime>
#include <memory>

namespace shadebench {
namespace {
constexpr float kBackground[4] = {0.0f, 0.0f, 0.0f, 1.0f};  // the reference's background too

// CPU time of the whole process (every thread: the driver's worker threads too), in ms.
double process_cpu_ms() {
  timespec ts{};
  if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts) != 0) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

std::chrono::steady_clock::time_point& run_start() {
  static std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  return start;
}
}  // namespace

void mark_run_start() { run_start() = std::chrono::steady_clock::now(); }

double seconds_since_start(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(t - run_start()).count();
}

void measure_round(const RenderTarget& target, const std::function<void(int)>& draw, ClockKind clock,
                   const RoundBudget& budget, uint32_t round, CaseTiming& timing) {
  using Clock = std::chrono::steady_clock;
  target.bind();
  for (size_t i = 0; i < budget.warmup; ++i) {
    target.clear(kBackground);
    draw(static_cast<int>(timing.next_frame++));
    glFinish();
  }
  std::unique_ptr<GpuTimerRing> ring;
  std::vector<double> gpu_round;
  if (clock == ClockKind::Gpu) {
    ring = std::make_unique<GpuTimerRing>();
    gpu_round.reserve(budget.frames_cap);
    ring->results = &gpu_round;
  }
  timing.frames.reserve(budget.frames_cap);
  std::vector<double> wall_round, cpu_round, start_round;
  wall_round.reserve(budget.frames_cap);
  cpu_round.reserve(budget.frames_cap);
  start_round.reserve(budget.frames_cap);
  auto total_frames = [&] { return timing.frames.size() + wall_round.size(); };
  double wall_total = timing.measured_ms;
  while (total_frames() < budget.frames_cap && wall_total < budget.ms_cap &&
         (total_frames() < budget.frames_at_least || wall_total < budget.ms_at_least ||
          wall_round.size() < budget.frames_this_round_at_least)) {
    const double cpu0 = process_cpu_ms();
    auto t0 = Clock::now();
    start_round.push_back(seconds_since_start(t0));
    if (ring) ring->begin();
    target.clear(kBackground);
    draw(static_cast<int>(timing.next_frame++));
    if (ring) ring->end();
    glFinish();
    double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    cpu_round.push_back(process_cpu_ms() - cpu0);
    wall_round.push_back(ms);
    wall_total += ms;
  }
  if (ring) ring->drain();
  // The frame time comes from the selected clock; the wall clock bounds the loop either way.
  const std::vector<double>& chosen = clock == ClockKind::Gpu ? gpu_round : wall_round;
  // The timer ring yields one result per frame; a lost query must not make the indexing below throw.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto cpu_of = [&](size_t i) { return i < cpu_round.size() ? cpu_round[i] : nan; };
  auto start_of = [&](size_t i) { return i < start_round.size() ? start_round[i] : nan; };
  uint32_t first = static_cast<uint32_t>(timing.frames.size());
  for (size_t i = 0; i < chosen.size(); ++i) {
    timing.frames.push_back(FrameSample{round, first + static_cast<uint32_t>(i), chosen[i], cpu_of(i), start_of(i)});
  }
  if (clock == ClockKind::Gpu) timing.gpu_ms.insert(timing.gpu_ms.end(), gpu_round.begin(), gpu_round.end());
  // Budgets are in wall time (what the user waits for), whatever clock the samples come from.
  timing.measured_ms = wall_total;
}

}  // namespace shadebench
