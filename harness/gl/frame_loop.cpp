#include "harness/gl/frame_loop.h"

#include <ctime>
#include <limits>
#include <memory>

namespace shadebench {
namespace {
constexpr float kBackground[4] = {0.0f, 0.0f, 0.0f, 1.0f};  // the reference's background too

double process_cpu_ms() {
  timespec ts{};
  if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts) != 0) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}
}  // namespace

double measure_frames(const RenderTarget& target, const std::function<void(int)>& draw, ClockKind clock, const FrameBudget& budget,
                      uint32_t& next_frame, std::vector<FrameTime>& out, std::chrono::steady_clock::time_point epoch) {
  using Clock = std::chrono::steady_clock;
  target.bind();
  const auto warmup_start = Clock::now();
  for (size_t i = 0; i < budget.warmup; ++i) {  // --max-time bounds the warm-up too
    target.clear(kBackground);
    draw(static_cast<int>(next_frame++));
    glFinish();
    if (std::chrono::duration<double, std::milli>(Clock::now() - warmup_start).count() > budget.ms_cap) break;
  }
  std::unique_ptr<GpuTimerRing> ring;
  std::vector<double> gpu_ms;
  if (clock == ClockKind::Gpu) {
    ring = std::make_unique<GpuTimerRing>();
    gpu_ms.reserve(budget.frames_cap);
    ring->results = &gpu_ms;
  }
  const size_t first = out.size();
  out.reserve(first + budget.frames_cap);  // no allocation inside the loop
  double wall_ms = 0.0;
  size_t n = 0;
  while (n < budget.frames_cap && wall_ms < budget.ms_cap && (n < budget.frames_at_least || wall_ms < budget.ms_at_least)) {
    const double cpu0 = process_cpu_ms();
    const auto t0 = Clock::now();
    if (ring) ring->begin();
    target.clear(kBackground);
    draw(static_cast<int>(next_frame++));
    if (ring) ring->end();
    glFinish();
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    out.push_back(FrameTime{ms, process_cpu_ms() - cpu0, std::chrono::duration<double>(t0 - epoch).count()});
    wall_ms += ms;
    ++n;
  }
  if (ring) {
    ring->drain();
    // On the gpu clock a frame's time is its timer query; a lost query leaves it NaN, never misaligned.
    for (size_t i = 0; i < n; ++i) out[first + i].ms = i < gpu_ms.size() ? gpu_ms[i] : std::numeric_limits<double>::quiet_NaN();
  }
  return wall_ms;
}

}  // namespace shadebench
