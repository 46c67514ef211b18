// compare's suite gate: the matched cases as one workload per round, divided by the round's
// calibration, judged like a case, across machine states included.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "harness/compare/comparison.h"

namespace shadebench {
namespace {

// A run of 15 rounds on a software renderer: round r in machine state factor[r]; the calibration
// burst takes 2 ms * factor * calibration_only, case i (5 + i) ms * factor^response[i] * slowdown.
RunData suite_run(const std::vector<double>& factor, const std::vector<double>& response, double slowdown,
                  double calibration_only = 1.0) {
  RunData r;
  r.dir = "synthetic";
  r.meta = {{"gl", {{"renderer", "llvmpipe"}, {"version", "4.5"}, {"software_rasteriser", true}}},
            {"config", {{"clock_resolved", "wall"}}}};
  r.results.header = {"case", "scene", "triangles", "lights", "variant", "width", "height", "backend", "color_format",
                      "status", "draw_path"};
  r.results.rows.push_back({"calibration", "calibration", "1", "0", "calibration", "640", "360", "egl", "rgba8", "ok", "arrays"});
  for (size_t i = 0; i < response.size(); ++i)
    r.results.rows.push_back({"case" + std::to_string(i), "spheres", std::to_string(1000 + i), "1", "pixel", "640", "360",
                              "egl", "rgba8", "ok", "elements"});
  double t = 0.0;
  uint32_t frame = 0;
  for (size_t k = 0; k < factor.size(); ++k) {
    const uint32_t round = static_cast<uint32_t>(k + 1);
    for (size_t i = 0; i < response.size(); ++i) {
      const double cal = 2.0 * factor[k] * calibration_only;
      for (int f = 0; f < 3; ++f, t += 0.01) r.frames["calibration"].push_back({round, frame++, cal, cal, t});
      // A little deterministic noise per round and case, so that the rank tests see no ties.
      const double ms = (5.0 + i) * std::pow(factor[k], response[i]) * slowdown * (1.0 + 0.004 * std::sin(1.3 * k + 2.1 * i));
      for (int f = 0; f < 5; ++f, t += 0.01) r.frames["case" + std::to_string(i)].push_back({round, frame++, ms, ms, t});
    }
  }
  return r;
}

// Twelve cases that respond to a change of state from c^0.8 to c^1.2, on average like the calibration
// (mean response 1).
const std::vector<double> kResponses = {0.8, 0.85, 0.9, 0.95, 0.98, 0.99, 1.01, 1.02, 1.05, 1.1, 1.15, 1.2};

TEST(CompareSuite, AcrossStatesAnUnchangedSuiteIsUnchanged) {
  const RunData base = suite_run(std::vector<double>(15, 1.0), kResponses, 1.0);
  const Comparison c = compare_runs(base, suite_run(std::vector<double>(15, 1.4), kResponses, 1.0), {});
  EXPECT_EQ(c.unreliable, 12u);  // no common state: every case only judged past its wide margin
  EXPECT_EQ(c.suite.cases, 12u);
  EXPECT_NEAR(c.suite.ratio, 1.0, 0.005);  // 1.4^(mean response - 1) = 1
  EXPECT_NEAR(c.suite.calibration_ratio, 1.4, 1e-9);
  EXPECT_EQ(c.suite.verdict, Verdict::Unchanged);
  EXPECT_FALSE(c.any_regression());
  // Cases that respond 10% more than the calibration on average (c^0.9 to c^1.3): the suite's ratio
  // 1.4^0.1 = 1.034 stays inside the threshold (measured here: within 0.961-1.044 over 1540 A/A pairs).
  std::vector<double> more = kResponses;
  for (double& r : more) r += 0.1;
  const Comparison m = compare_runs(suite_run(std::vector<double>(15, 1.0), more, 1.0), suite_run(std::vector<double>(15, 1.4), more, 1.0), {});
  EXPECT_NEAR(m.suite.ratio, std::pow(1.4, 0.1), 0.003);
  EXPECT_EQ(m.suite.verdict, Verdict::Unchanged);
}

TEST(CompareSuite, AcrossStatesEveryCaseEightPercentSlowerIsASuiteRegression) {
  const RunData base = suite_run(std::vector<double>(15, 1.0), kResponses, 1.0);
  for (double state : {1.4, 0.7}) {  // the new run in a slower, then in a faster state
    const Comparison c = compare_runs(base, suite_run(std::vector<double>(15, state), kResponses, 1.08), {});
    EXPECT_EQ(c.regressions, 0u) << state;  // each case alone stays inside its margin of 1.05 c
    EXPECT_EQ(c.suite.cases, 12u);
    EXPECT_EQ(c.suite.verdict, Verdict::Regression) << state;
    EXPECT_NEAR(c.suite.ratio, 1.08, 0.005) << state;
    EXPECT_NEAR(c.suite.raw_ratio, 1.08 * state, 0.01) << state;  // the raw ratio carries the state change
    // Every round of the new run past every round of the baseline: U = 0 for 15 and 15, z = (112.5 -
    // 0.5) / sqrt(15 * 15 * 31 / 12); scipy.stats.mannwhitneyu(method='asymptotic') gives 3.3918e-06.
    EXPECT_NEAR(c.suite.p_value, 3.3918213908250945e-06, 1e-12) << state;
    EXPECT_EQ(c.suite.rounds_base, 15u);
    EXPECT_EQ(c.suite.rounds_new, 15u);
    EXPECT_TRUE(c.suite.significant) << state;
    // The suite is one more test in Holm's family: the smallest p of 12 case tests and the suite's is
    // tested at alpha / 13 (with --no-suite below, alpha / 12).
    double smallest_level = 1.0;
    for (const auto& k : c.cases) smallest_level = std::min(smallest_level, k.tests.at(1).alpha_used);
    EXPECT_DOUBLE_EQ(smallest_level, 0.01 / 13) << state;
    EXPECT_LT(c.suite.ratio_lo, c.suite.ratio);
    EXPECT_GT(c.suite.ratio_hi, c.suite.ratio);
    EXPECT_TRUE(c.any_regression()) << state;
  }
  // And 8% faster is an improvement of the suite.
  EXPECT_EQ(compare_runs(base, suite_run(std::vector<double>(15, 1.4), kResponses, 1.0 / 1.08), {}).suite.verdict,
            Verdict::Improvement);
  // --no-suite: no verdict on it.
  CompareOptions off;
  off.min_suite_cases = 0;
  const Comparison c = compare_runs(base, suite_run(std::vector<double>(15, 1.4), kResponses, 1.08), off);
  EXPECT_EQ(c.suite.verdict, Verdict::Unreliable);
  EXPECT_FALSE(c.any_regression());
  double smallest_level = 1.0;
  for (const auto& k : c.cases) smallest_level = std::min(smallest_level, k.tests.at(1).alpha_used);
  EXPECT_DOUBLE_EQ(smallest_level, 0.01 / 12);
}

TEST(CompareSuite, AUniformSlowdownOfEverythingIsTheMachine) {
  // Every case and the calibration 30% slower (responses all 1): the suite's calibrated ratio is 1.
  const std::vector<double> uniform(12, 1.0);
  const Comparison c = compare_runs(suite_run(std::vector<double>(15, 1.0), uniform, 1.0),
                                    suite_run(std::vector<double>(15, 1.3), uniform, 1.0), {});
  EXPECT_NEAR(c.suite.ratio, 1.0, 0.005);
  EXPECT_NEAR(c.suite.raw_ratio, 1.3, 0.01);
  EXPECT_FALSE(c.any_regression());
}

TEST(CompareSuite, InOneStateTheRawRatioVetoesAChangeOnlyTheCalibrationShows) {
  // One state; the cases 3% slower, the calibration 3% faster: calibrated 1.062, raw 1.03.
  const std::vector<double> uniform(12, 1.0), one_state(15, 1.0);
  const Comparison c = compare_runs(suite_run(one_state, uniform, 1.0), suite_run(one_state, uniform, 1.03, 0.97), {});
  EXPECT_NEAR(c.suite.ratio, 1.03 / 0.97, 0.005);
  EXPECT_TRUE(c.suite.significant);
  EXPECT_EQ(c.suite.verdict, Verdict::Unchanged);
  EXPECT_NE(c.suite.note.find("only the calibration changed"), std::string::npos) << c.suite.note;
  // While 8% slower in that state is a regression of every case and of the suite.
  const Comparison slow = compare_runs(suite_run(one_state, uniform, 1.0), suite_run(one_state, uniform, 1.08), {});
  EXPECT_EQ(slow.regressions, 12u);
  EXPECT_EQ(slow.suite.verdict, Verdict::Regression);
}

TEST(CompareSuite, FewerThanEightTestedCasesGiveNoSuiteVerdict) {
  const std::vector<double> seven(kResponses.begin(), kResponses.begin() + 7);
  const Comparison c = compare_runs(suite_run(std::vector<double>(15, 1.0), seven, 1.0),
                                    suite_run(std::vector<double>(15, 1.4), seven, 1.2), {});
  EXPECT_EQ(c.suite.cases, 7u);
  EXPECT_EQ(c.suite.verdict, Verdict::Unreliable);
  EXPECT_NE(c.suite.note.find("7 cases, fewer than 8"), std::string::npos) << c.suite.note;
  EXPECT_FALSE(c.any_regression());
}

TEST(CompareSuite, OnlyRoundsThatMeasuredEveryCaseCount) {
  // The new run's first case has no frames in rounds 1-7: 8 rounds measured every case, fewer than 9.
  RunData fresh = suite_run(std::vector<double>(15, 1.0), kResponses, 1.3);
  auto& frames = fresh.frames["case0"];
  frames.erase(std::remove_if(frames.begin(), frames.end(), [](const FrameSample& f) { return f.round <= 7; }), frames.end());
  const Comparison c = compare_runs(suite_run(std::vector<double>(15, 1.0), kResponses, 1.0), fresh, {});
  EXPECT_EQ(c.suite.rounds_new, 8u);
  EXPECT_EQ(c.suite.verdict, Verdict::Unreliable);
  EXPECT_NE(c.suite.note.find("only 15 and 8 rounds measured every case"), std::string::npos) << c.suite.note;
  EXPECT_GT(c.regressions, 0u);  // the cases themselves are judged as before
}

}  // namespace
}  // namespace shadebench
