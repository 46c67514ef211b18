// An approximation's frame time against its sibling's (harness/app/compare/sibling_timing.h): per
// process the ratio of the medians, Hodges-Lehmann on their logs; expected values by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "harness/app/compare/sibling_timing.h"
#include "harness/app/run_folder/run_folder.h"

namespace shadebench {
namespace {

std::vector<FrameRecord> frames(uint32_t process, std::initializer_list<double> ms) {
  std::vector<FrameRecord> out;
  for (double v : ms) {
    FrameRecord f;
    f.process = process;
    f.ms = v;
    out.push_back(f);
  }
  return out;
}
void append(std::vector<FrameRecord>& to, const std::vector<FrameRecord>& more) { to.insert(to.end(), more.begin(), more.end()); }

// Eight processes whose machine speed differs (1 to 8 times slower) but where the approximation always
// takes half its sibling's time: each ratio is 0.5, and so are the estimate and both ends of its interval.
TEST(SiblingTiming, ASpeedThatMovesBothCancels) {
  std::vector<FrameRecord> a, s;
  std::set<uint32_t> finished;
  for (uint32_t p = 1; p <= 8; ++p) {
    append(a, frames(p, {1.0 * p, 100.0, 0.5 * p}));  // median p
    append(s, frames(p, {2.0 * p, 2.0 * p, 1e-3}));   // median 2p
    finished.insert(p);
  }
  const SiblingTiming t = sibling_timing(a, s, SampleClock::Frame, finished);
  EXPECT_EQ(t.processes, 8u);
  EXPECT_NEAR(t.ratio, 0.5, 1e-12);
  EXPECT_NEAR(t.lo, 0.5, 1e-12);
  EXPECT_NEAR(t.hi, 0.5, 1e-12);
}

// Ratios 1, 2 and 4 in three processes: the Walsh averages of their logs (0, L, 2L with L = ln 2) are
// 0, L/2, L, L, 3L/2, 2L, whose median is L: the ratio is 2. Three processes give no 95% interval.
// A process that is not finished, and one that measured only the approximation, are left out.
TEST(SiblingTiming, TheMedianOfTheWalshAveragesAndNoIntervalUnderSix) {
  std::vector<FrameRecord> a, s;
  append(a, frames(1, {3.0})), append(s, frames(1, {3.0}));
  append(a, frames(2, {4.0})), append(s, frames(2, {2.0}));
  append(a, frames(3, {8.0})), append(s, frames(3, {2.0}));
  append(a, frames(4, {100.0})), append(s, frames(4, {1.0}));  // not finished
  append(a, frames(5, {100.0}));                               // no sibling frames
  const SiblingTiming t = sibling_timing(a, s, SampleClock::Frame, {1, 2, 3, 5});
  EXPECT_EQ(t.processes, 3u);
  EXPECT_NEAR(t.ratio, 2.0, 1e-12);
  EXPECT_TRUE(std::isnan(t.lo));
  EXPECT_TRUE(std::isnan(t.hi));
  EXPECT_TRUE(std::isnan(sibling_timing(a, {}, SampleClock::Frame, {1}).ratio));
}

}  // namespace
}  // namespace shadebench
