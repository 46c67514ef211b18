// compare's machine-state matching and its choice of samples, on hand-made frames with start times.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "harness/compare/comparison.h"
#include "harness/compare/machine_state.h"
#include "harness/input_error.h"

namespace shadebench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(MachineState, EachRoundsStateIsTheMedianOfItsCalibrationFrames) {
  // Round 1: bursts at 2 and 3 ms (cpu 2, 2.2, 2.4, 3, 3, 3); round 2: 4, 4, 5 ms (cpu 4, 4, 4).
  std::vector<FrameSample> cal = {{1, 0, 2.0, 2.0, 0.00}, {1, 1, 2.0, 2.2, 0.01}, {1, 2, 2.0, 2.4, 0.02},
                                  {1, 3, 3.0, 3.0, 0.50}, {1, 4, 3.0, 3.0, 0.51}, {1, 5, 3.0, 3.0, 0.52},
                                  {2, 6, 4.0, 4.0, 1.00}, {2, 7, 4.0, 4.0, 1.01}, {2, 8, 5.0, 4.0, 1.02}};
  std::vector<FrameSample> frames = {{1, 0, 10.0, 20.0, 0.10}, {1, 1, 11.0, 21.0, 0.11}, {1, 2, 12.0, 22.0, 0.12},
                                     {2, 3, 13.0, 23.0, 1.10}, {3, 4, 7.0, 7.0, 2.0}};
  std::vector<RoundSample> s = round_samples(frames, cal, SampleClock::Frame);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_DOUBLE_EQ(s[0].value, 11.0);
  EXPECT_DOUBLE_EQ(s[0].state, 2.5);  // median of 2, 2, 2, 3, 3, 3
  EXPECT_DOUBLE_EQ(s[1].value, 13.0);
  EXPECT_DOUBLE_EQ(s[1].state, 4.0);  // median of 4, 4, 5
  EXPECT_TRUE(std::isnan(s[2].state));  // no calibration in round 3
  std::vector<RoundSample> c = round_samples(frames, cal, SampleClock::Cpu);
  EXPECT_DOUBLE_EQ(c[0].value, 21.0);
  EXPECT_DOUBLE_EQ(c[0].state, 2.7);  // median of 2, 2.2, 2.4, 3, 3, 3
}

std::vector<RoundSample> states(const std::vector<double>& s) {
  std::vector<RoundSample> out;
  for (size_t i = 0; i < s.size(); ++i) out.push_back({static_cast<uint32_t>(i + 1), 1.0, s[i]});
  return out;
}

TEST(MachineState, MatchesTheLevelMostRoundsOfBothRunsShare) {
  // Baseline: five rounds near 2.5 ms, four near 3.5; new: three near 2.5, six near 3.5. At 2.5 the
  // smaller count is 3, at 3.5 it is 4: the rounds near 3.5 are compared.
  StateMatch m = match_states(states({2.5, 2.52, 2.49, 3.5, 3.45, 2.5, 3.52, 2.51, 3.48}),
                              states({3.5, 3.5, 2.5, 3.47, 3.51, 2.53, 3.49, 2.5, 3.5}), 0.05);
  EXPECT_NEAR(m.level, 3.5, 0.06);
  EXPECT_EQ(m.kept_base, 4u);
  EXPECT_EQ(m.kept_new, 6u);
  EXPECT_EQ(m.keep_base, (std::vector<bool>{false, false, false, true, true, false, true, false, true}));
  // A round 6% off the level is out at 5% tolerance, in at 10%.
  StateMatch tight = match_states(states({1.0, 1.0}), states({1.0, 1.06}), 0.05);
  EXPECT_EQ(tight.kept_new, 1u);
  EXPECT_EQ(match_states(states({1.0, 1.0}), states({1.0, 1.06}), 0.10).kept_new, 2u);
  // Infinite tolerance keeps everything, even rounds without a state.
  StateMatch all = match_states(states({1.0, kNaN}), states({9.0}), std::numeric_limits<double>::infinity());
  EXPECT_EQ(all.kept_base, 2u);
  EXPECT_EQ(all.kept_new, 1u);
  // Nothing shared: nothing kept on one side.
  StateMatch none = match_states(states({1.0, 1.0}), states({2.0, 2.0}), 0.05);
  EXPECT_EQ(std::min(none.kept_base, none.kept_new), 0u);
}

TEST(MachineState, AcrossStatesEachRunKeepsItsLevelNearestTheOther) {
  // Baseline (a pool of two runs): 4 rounds at 2.6, 5 at 3.5; new: 4 at 3.8, 1 at 5.0. With at least
  // 4 rounds to a level, the baseline's levels are 2.6 and 3.5 and the new run's 3.8: 3.5 and 3.8 are
  // the closest pair, so the rounds at 2.6 and at 5.0 are left out.
  StateMatch m = nearest_states(states({2.6, 2.6, 2.61, 2.59, 3.5, 3.52, 3.48, 3.5, 3.51}),
                                states({3.8, 3.82, 5.0, 3.79, 3.8}), 0.04, 4);
  EXPECT_EQ(m.keep_base, (std::vector<bool>{false, false, false, false, true, true, true, true, true}));
  EXPECT_EQ(m.keep_new, (std::vector<bool>{true, true, false, true, true}));
  EXPECT_EQ(m.kept_base, 5u);
  EXPECT_EQ(m.kept_new, 4u);
  // A run whose states spread with no level of 4 rounds keeps nothing: it is not compared across
  // states (its mixture of states would land each case's ratio somewhere else).
  StateMatch spread = nearest_states(states({2.6, 2.6, 2.6, 2.6}), states({3.0, 3.2, 3.4, 3.6, 3.8}), 0.04, 4);
  EXPECT_EQ(spread.kept_new, 0u);
  EXPECT_EQ(spread.keep_new, std::vector<bool>(5, false));
}

// A run of `rounds` rounds whose round r runs in state factor[r]: the calibration burst before each
// case-round takes calibration_ms * factor, the case case_ms * response(factor); cpu_ms = ms * cpu_scale.
RunData timed_run(const std::vector<double>& factor, double case_ms, double case_response, double cpu_scale = 1.0,
                  bool software_wall = true, const std::string& draw_path = "elements") {
  RunData r;
  r.dir = "synthetic";
  r.meta = {{"gl", {{"renderer", "llvmpipe"}, {"version", "4.5"}, {"software_rasteriser", software_wall}}},
            {"config", {{"clock_resolved", "wall"}}}};
  r.results.header = {"case", "scene", "triangles", "lights", "variant", "width", "height", "backend", "color_format",
                      "status", "draw_path"};
  r.results.rows.push_back({"calibration", "calibration", "1", "0", "calibration", "640", "360", "egl", "rgba8", "ok", "arrays"});
  r.results.rows.push_back({"pixel", "spheres", "1008", "1", "pixel", "640", "360", "egl", "rgba8", "ok", draw_path});
  double t = 0.0;
  uint32_t cal_frame = 0, case_frame = 0;
  for (size_t i = 0; i < factor.size(); ++i) {
    const uint32_t round = static_cast<uint32_t>(i + 1);
    const double f = factor[i];
    for (int k = 0; k < 3; ++k, t += 0.01) r.frames["calibration"].push_back({round, cal_frame++, 2.0 * f, 2.0 * f, t});
    // The case's response to the state: case_response per unit of the calibration's.
    const double ms = case_ms * (1.0 + case_response * (f - 1.0)) * (1.0 + 0.002 * std::sin(1.7 * i));
    for (int k = 0; k < 5; ++k, t += 0.01) r.frames["pixel"].push_back({round, case_frame++, ms, ms * cpu_scale, t});
    t += 0.5;
  }
  return r;
}

std::vector<double> fifteen(double normal, double other, size_t others) {
  std::vector<double> f(15, normal);
  for (size_t i = 0; i < others; ++i) f[14 - 2 * i] = other;
  return f;
}

TEST(CompareStates, RoundsInAnotherMachineStateAreLeftOut) {
  // The new run spends 5 of 15 rounds in a state where the calibration is 1.4x slower and the case
  // 2.4x (it responds 3.5 times as much): the 10 rounds in the common state say unchanged.
  RunData base = timed_run(fifteen(1.0, 1.0, 0), 10.0, 3.5);
  RunData fresh = timed_run(fifteen(1.0, 1.4, 5), 10.0, 3.5);
  Comparison c = compare_runs(base, fresh, {});
  ASSERT_EQ(c.cases.size(), 1u);
  EXPECT_EQ(c.cases[0].n_base, 15u);
  EXPECT_EQ(c.cases[0].n_new, 10u);
  EXPECT_EQ(c.cases[0].tests.at(0).rounds_new, 15u);
  ASSERT_EQ(c.cases[0].tests.size(), 2u);  // frame times (shown) and CPU time (gating), on the same rounds
  EXPECT_EQ(c.cases[0].tests[1].n_new, 10u);
  EXPECT_EQ(c.cases[0].clock, SampleClock::Cpu);
  EXPECT_EQ(c.cases[0].verdict, Verdict::Unchanged);
  EXPECT_NEAR(c.cases[0].ratio, 1.0, 0.01);
  // A 20% slowdown of the case in the common state is a regression all the same.
  Comparison slow = compare_runs(base, timed_run(fifteen(1.0, 1.4, 5), 12.0, 3.5), {});
  EXPECT_EQ(slow.cases[0].verdict, Verdict::Regression);
  EXPECT_NEAR(slow.cases[0].ratio, 1.2, 0.01);
}

TEST(CompareStates, TooFewRoundsInACommonStateAreUnreliableNotJudged) {
  // 10 of the new run's rounds in the slow state: only 5 shared, fewer than 9.
  Comparison c = compare_runs(timed_run(fifteen(1.0, 1.0, 0), 10.0, 3.5), timed_run(fifteen(1.0, 1.4, 7), 10.0, 3.5), {});
  EXPECT_EQ(c.cases[0].verdict, Verdict::Unreliable);
  EXPECT_NE(c.cases[0].note.find("common machine state"), std::string::npos) << c.cases[0].note;
  EXPECT_FALSE(c.any_regression());
  // With an infinite tolerance every round counts and the case is judged.
  CompareOptions all;
  all.state_tolerance = std::numeric_limits<double>::infinity();
  const CaseComparison k = compare_runs(timed_run(fifteen(1.0, 1.0, 0), 10.0, 3.5), timed_run(fifteen(1.0, 1.4, 7), 10.0, 3.5), all).cases[0];
  EXPECT_EQ(k.n_new, 15u);
  EXPECT_NE(k.verdict, Verdict::Unreliable);
}

TEST(CompareStates, AcrossStatesOnlyAChangePastTheWiderMarginIsJudged) {
  // Every round of the new run in a state where the calibration is 1.2x slower: no common state. The
  // cutoff across states is 1.05 * 1.2 = 1.26 (worked by hand).
  const std::vector<double> slow_state(15, 1.2);
  RunData base = timed_run(fifteen(1.0, 1.0, 0), 10.0, 1.0);
  // A case that responds to the state 1.5x as much as the calibration (1.3 against 1.2: inside the
  // measured range of responses) is not flagged: its calibrated ratio 1.083 is below the cutoff.
  const CaseComparison same = compare_runs(base, timed_run(slow_state, 10.0, 1.5), {}).cases.at(0);
  EXPECT_EQ(same.verdict, Verdict::Unreliable);
  EXPECT_TRUE(same.across_states);
  EXPECT_NEAR(same.cutoff, 1.26, 1e-3);
  EXPECT_NE(same.note.find("judged across states: a change must pass 26%"), std::string::npos) << same.note;
  // A 10% slowdown is below it too: not seen, and said so (unreliable).
  EXPECT_EQ(compare_runs(base, timed_run(slow_state, 11.0, 1.0), {}).cases.at(0).verdict, Verdict::Unreliable);
  // A 60% slowdown is a regression although the machine changed state between the runs.
  const Comparison gross = compare_runs(base, timed_run(slow_state, 16.0, 1.0), {});
  EXPECT_EQ(gross.cases.at(0).verdict, Verdict::Regression);
  EXPECT_NEAR(gross.cases.at(0).ratio, 1.6, 0.01);
  EXPECT_TRUE(gross.any_regression());
  // And a 40% speed-up an improvement: below 0.95 / 1.2 = 0.7917.
  EXPECT_EQ(compare_runs(base, timed_run(slow_state, 6.0, 1.0), {}).cases.at(0).verdict, Verdict::Improvement);
  // Turned off, nothing is judged across states.
  CompareOptions off;
  off.cross_state_exponent = -1.0;
  const CaseComparison unjudged = compare_runs(base, timed_run(slow_state, 16.0, 1.0), off).cases.at(0);
  EXPECT_EQ(unjudged.verdict, Verdict::Unreliable);
  EXPECT_FALSE(unjudged.across_states);
  // A new run that held no state for 9 rounds (5 rounds at 1.12x, 3 at 1.05x, 7 at 1.6x) is not
  // judged across states either, however large the change: its rounds mix states.
  const std::vector<double> mixed = {1.12, 1.12, 1.12, 1.12, 1.12, 1.05, 1.05, 1.05, 1.6, 1.6, 1.6, 1.6, 1.6, 1.6, 1.6};
  const CaseComparison spread = compare_runs(base, timed_run(mixed, 16.0, 1.0), {}).cases.at(0);
  EXPECT_EQ(spread.verdict, Verdict::Unreliable);
  EXPECT_FALSE(spread.across_states);
  EXPECT_NE(spread.note.find("the new run held no machine state for 9 rounds"), std::string::npos) << spread.note;
  // Both runs mixed: said so.
  const CaseComparison both = compare_runs(timed_run(mixed, 10.0, 1.0), timed_run(mixed, 16.0, 1.0), {}).cases.at(0);
  EXPECT_NE(both.note.find("neither run held a machine state for 9 rounds"), std::string::npos) << both.note;
  // Too few rounds a side at all (here 5) are never judged, whatever the change.
  const std::vector<double> five(5, 1.0), five_slow(5, 1.2);
  EXPECT_EQ(compare_runs(timed_run(five, 10.0, 1.0), timed_run(five_slow, 30.0, 1.0), {}).cases.at(0).verdict, Verdict::Unreliable);
}

TEST(CompareStates, OnASoftwareRendererTheCpuTimeGatesAndTheFrameTimeIsShown) {
  // The new run's wall time doubled while its CPU time did not: a neighbour on the other core (whose
  // effect on the calibration's wall time this synthetic run leaves out), or a stall.
  RunData base = timed_run(fifteen(1.0, 1.0, 0), 10.0, 1.0, 1.5);
  RunData stretched = base;
  for (auto& f : stretched.frames["pixel"]) f.ms *= 2.0;
  Comparison c = compare_runs(base, stretched, {});
  EXPECT_EQ(c.clocks, (std::vector<TestedClock>{{SampleClock::Frame, false}, {SampleClock::Cpu, true}}));
  ASSERT_EQ(c.cases[0].tests.size(), 2u);
  EXPECT_NEAR(c.cases[0].tests[0].raw_ratio, 2.0, 1e-9);  // shown
  EXPECT_NEAR(c.cases[0].tests[1].raw_ratio, 1.0, 1e-9);
  EXPECT_EQ(c.cases[0].verdict, Verdict::Unchanged);
  EXPECT_EQ(c.cases[0].clock, SampleClock::Cpu);
  // More work per frame shows in the CPU time, even where more cores at work hide it in the wall time.
  RunData busier = base;
  for (auto& f : busier.frames["pixel"]) f.cpu_ms *= 1.3;
  Comparison w = compare_runs(base, busier, {});
  EXPECT_EQ(w.cases[0].verdict, Verdict::Regression);
  EXPECT_NEAR(w.cases[0].ratio, 1.3, 1e-9);
  EXPECT_DOUBLE_EQ(w.cases[0].alpha_used, 0.01);  // one gating test: Holm's level is alpha itself
  // --samples both gates on either clock (Holm over both tests), --samples frame on the frame times.
  CompareOptions both;
  both.samples = SampleChoice::Both;
  Comparison b = compare_runs(base, stretched, both);
  EXPECT_EQ(b.cases[0].verdict, Verdict::Regression);
  EXPECT_EQ(b.cases[0].clock, SampleClock::Frame);
  EXPECT_DOUBLE_EQ(compare_runs(base, busier, both).cases[0].alpha_used, 0.01 / 2);
  CompareOptions frame;
  frame.samples = SampleChoice::Frame;
  EXPECT_EQ(compare_runs(base, stretched, frame).cases[0].verdict, Verdict::Regression);
  EXPECT_EQ(compare_runs(base, busier, frame).cases[0].verdict, Verdict::Unchanged);
  // On a GPU (not a software rasteriser) auto means the frame times alone.
  RunData gpu_base = timed_run(fifteen(1.0, 1.0, 0), 10.0, 1.0, 1.5, false);
  EXPECT_EQ(resolve_samples(gpu_base, gpu_base, SampleChoice::Auto), (std::vector<TestedClock>{{SampleClock::Frame, true}}));
  // Runs without cpu_ms: auto tests frame times; asking for cpu is an input error.
  RunData old = base;
  for (auto& [id, frames] : old.frames)
    for (auto& f : frames) f.cpu_ms = kNaN;
  EXPECT_EQ(resolve_samples(old, base, SampleChoice::Auto), (std::vector<TestedClock>{{SampleClock::Frame, true}}));
  EXPECT_THROW(resolve_samples(old, base, SampleChoice::Cpu), InputError);
  EXPECT_THROW(resolve_samples(old, base, SampleChoice::Both), InputError);
}

TEST(CompareStates, PooledBaselinesLetANewRunFindItsState) {
  // One baseline ran in state 1.0, another in state 1.3 (the case 2x slower there); the new run is in
  // state 1.3 throughout. Against the first alone nothing is comparable; against both pooled, the
  // second's 15 rounds are.
  const std::vector<double> slow_state(15, 1.3);
  RunData fast = timed_run(fifteen(1.0, 1.0, 0), 10.0, 3.5);
  RunData slow = timed_run(slow_state, 10.0, 3.5);
  RunData fresh = timed_run(slow_state, 10.0, 3.5);
  // (This case responds 2.05x to a 1.3x state, c^2.7, beyond the c^1.9 measured here, so judged
  // across states it would pass the wider margin: one more reason to pool. Without that judgement:)
  CompareOptions no_cross_state;
  no_cross_state.cross_state_exponent = -1.0;
  EXPECT_EQ(compare_runs(fast, fresh, no_cross_state).cases[0].verdict, Verdict::Unreliable);
  RunData pooled = pool_runs({fast, slow});
  Comparison c = compare_runs(pooled, fresh, {});
  EXPECT_EQ(c.cases[0].verdict, Verdict::Unchanged);
  EXPECT_EQ(c.cases[0].n_base, 15u);
  EXPECT_EQ(c.cases[0].tests.at(1).rounds_base, 30u);
  EXPECT_NEAR(c.cases[0].ratio, 1.0, 0.01);
  // A 20% slowdown in that state is a regression.
  EXPECT_EQ(compare_runs(pooled, timed_run(slow_state, 12.0, 3.5), {}).cases[0].verdict, Verdict::Regression);
  // Baselines from different renderers are refused.
  RunData other = slow;
  other.meta["gl"]["renderer"] = "NVIDIA H100";
  EXPECT_THROW(pool_runs({fast, other}), InputError);
}

TEST(CompareStates, AChangedDrawPathIsNoted) {
  Comparison c = compare_runs(timed_run(fifteen(1.0, 1.0, 0), 10.0, 1.0), timed_run(fifteen(1.0, 1.0, 0), 10.0, 1.0, 1.0, true, "arrays"), {});
  EXPECT_NE(c.cases[0].remark.find("draw path elements -> arrays"), std::string::npos) << c.cases[0].remark;
}

}  // namespace
}  // namespace shadebench
