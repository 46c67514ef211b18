// The timed loop keeps its budget: at least the frames and the time asked for, never past the caps,
// one time per frame on either clock.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "harness/gl/frame_loop.h"
#include "tests/support/gl.h"

namespace shadebench {
namespace {

struct Loop {
  GlContext& context = test::egl();  // current before the target is made
  RenderTarget target{32, 32, ColorFormat::Rgba8, false};
  uint32_t next = 0;
  std::vector<FrameTime> out;
  int draws = 0;
  double run(const FrameBudget& b, ClockKind clock = ClockKind::Wall) {
    return measure_frames(
        target, [this](int) { ++draws; }, clock, b, next, out, std::chrono::steady_clock::now());
  }
};

TEST(FrameLoop, WarmupIsDrawnButNotMeasured) {
  Loop l;
  l.run(FrameBudget{3, 5, 0.0, 5, 1e18});
  EXPECT_EQ(l.out.size(), 5u);
  EXPECT_EQ(l.draws, 8);
  EXPECT_EQ(l.next, 8u);  // the animation frame index counts the warm-up frames too
  for (const auto& f : l.out) {
    EXPECT_GT(f.ms, 0.0);
    EXPECT_TRUE(std::isfinite(f.cpu_ms));
    EXPECT_GE(f.start_s, 0.0);
  }
}

TEST(FrameLoop, MinimumTimeAddsFramesAndTheCapsWin) {
  Loop l;
  const double ms = l.run(FrameBudget{0, 1, 30.0, 100000, 1e18});  // 1 frame, but 30 ms of them
  EXPECT_GE(ms, 30.0);
  EXPECT_GT(l.out.size(), 1u);
  Loop capped;
  capped.run(FrameBudget{0, 50, 0.0, 7, 1e18});  // the frame cap wins over the frames asked for
  EXPECT_EQ(capped.out.size(), 7u);
  Loop none;
  none.run(FrameBudget{0, 5, 0.0, 5, 0.0});  // a spent time cap: no frame
  EXPECT_TRUE(none.out.empty());
}

TEST(FrameLoop, TheGpuClockGivesOneTimerQueryPerFrame) {
  Loop l;
  l.run(FrameBudget{0, 9, 0.0, 9, 1e18}, ClockKind::Gpu);  // llvmpipe accepts the queries (their values do not cover rasterisation)
  ASSERT_EQ(l.out.size(), 9u);
  for (const auto& f : l.out) EXPECT_TRUE(std::isfinite(f.ms) && f.ms >= 0.0);
}

}  // namespace
}  // namespace shadebench
