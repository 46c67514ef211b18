#pragma once
// Which machine state each timed round ran in, read off the calibration bursts measured throughout
// it, and which rounds of two runs ran in a common state.
//
// Why: this machine, like a shared CI runner, switches between speed states within seconds (measured
// with scripts/bench_compare.sh: the calibration's CPU time per frame sat at 2.5, 3.5 or 4.0 ms for
// seconds at a time), and the workloads respond to a switch differently (one switch slowed one case by
// 5% and another by 50%), so no single calibration ratio cancels it. Comparing only the rounds that
// ran in the same state does; the calibration ratio then divides out what is left within the state.
#include <cstdint>
#include <vector>

#include "harness/output/results.h"

namespace shadebench {

// Which time of a frame the comparison uses: the run's frame time (`ms`, on its clock) or the
// process's CPU time in the frame (`cpu_ms`).
enum class SampleClock { Frame, Cpu };
double sample_of(const FrameSample& f, SampleClock clock);

struct RoundSample {
  uint32_t round = 0;
  double value = 0;  // the median of the case's frames in this round
  double state = 0;  // the median of the round's calibration frames; NaN when there are none
  // What the case is divided by: the product of the round's calibration medians, each to the case's
  // weight on it (CalibrationPart; the light calibration takes what the others leave of 1); NaN when a
  // weighted calibration has no frames in the round.
  double divisor = 0;
};

// One more calibration in a case's divisor, and the case's weight on it.
struct CalibrationPart {
  const std::vector<FrameSample>* frames = nullptr;
  double weight = 0;
};

// One sample per round of a case, in round order. The state is the median of all the calibration
// frames of the same round: the runner measures a short burst before every case, so they sample the
// whole round. (A state from the one burst right before the case was tried: 3 frames after a switch of
// workload were noisier than the state itself, and fewer rounds matched.) `parts` make the divisor;
// without them it is the state.
std::vector<RoundSample> round_samples(const std::vector<FrameSample>& frames, const std::vector<FrameSample>& calibration,
                                       SampleClock clock, const std::vector<CalibrationPart>& parts = {});

// A case's weight on the dense calibration: its triangles' place between the two calibrations' in log
// triangles, 0 at or below the calibration's, 1 at or above the dense one's. Why by triangles: the cases
// of a triangle count drifted together between runs, whatever their variant (calibration.h).
double calibration_weight(double triangles, double calibration_triangles, double dense_triangles);

struct StateMatch {
  double level = 0;  // the state the kept rounds share (NaN when nothing matched)
  std::vector<bool> keep_base, keep_new;
  size_t kept_base = 0, kept_new = 0;
};

// The state level that most rounds of both runs share (maximising the smaller count, then the total,
// then preferring the faster level), and the rounds within `tolerance` (relative) of it. An infinite
// tolerance keeps every round.
StateMatch match_states(const std::vector<RoundSample>& base, const std::vector<RoundSample>& fresh, double tolerance);

// For runs that share no state: in each run the rounds around one of its own levels (a level with at
// least `min_rounds` rounds within `tolerance`), choosing the two levels closest together. A run with
// no such level keeps nothing (its kept_base or kept_new is 0, the other run's its first level's
// rounds): it is not compared across states at all.
// Comparing two unimodal groups keeps the relation between a case's and the calibration's ratio that
// compare's cross-state margin assumes: over rounds that mix two states the Hodges-Lehmann ratios land
// at the edge between the mixture's groups, a different place for each case (measured: a pooled
// baseline with 13 rounds in the 2.6 ms state and 17 in the 3.5 ms state gave three cases ratios past
// the margin against a run in the 3.8 ms state; and a run with 5 rounds at 2.8, 3 at 2.6 and 7 at
// 4.0 ms, all of its rounds kept, raised 8-9 false regressions against each of 4 runs at 2.5 ms).
StateMatch nearest_states(const std::vector<RoundSample>& base, const std::vector<RoundSample>& fresh, double tolerance,
                          size_t min_rounds);

}  // namespace shadebench
