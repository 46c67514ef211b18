// compare's suite gate: Wilcoxon's signed-rank test against literal values, and the geometric mean of
// the cases' calibrated ratios as a verdict of its own, across machine states included.
#include <gtest/gtest.h>

#include <cmath>

#include "harness/compare/comparison.h"
#include "harness/compare/rank_tests.h"

namespace shadebench {
namespace {

TEST(SignedRank, ExactForSmallSamplesWithoutTies) {
  // Ranks 1..6, rank 3 negative: W- = 3; sign patterns of {1..6} with a sum <= 3: {}, {1}, {2}, {3},
  // {1,2} = 5 of 64, two-sided 10/64.
  SignedRank a = wilcoxon_signed_rank({1, 2, -3, 4, 5, 6});
  EXPECT_TRUE(a.exact);
  EXPECT_EQ(a.n, 6u);
  EXPECT_DOUBLE_EQ(a.w_plus, 18.0);
  EXPECT_DOUBLE_EQ(a.p_two_sided, 0.15625);
  // Eight positive: 2 / 2^8. A zero is dropped first (Wilcoxon's convention).
  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank({1, 2, 3, 4, 5, 6, 7, 8}).p_two_sided, 0.0078125);
  SignedRank z = wilcoxon_signed_rank({0, 1, 2, 3, 4, 5, 6, 7, 8});
  EXPECT_EQ(z.n, 8u);
  EXPECT_DOUBLE_EQ(z.p_two_sided, 0.0078125);
  // Ranks 2 and 5 negative of 10: W- = 7; sums <= 7 over subsets of {1..10}: 1+1+1+2+2+3+4+5 = 19,
  // two-sided 38/1024 (scipy.stats.wilcoxon, method='exact', gives 0.037109375 too).
  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank({0.5, -1.5, 2.5, 3.5, -4.5, 5.5, 6.5, 7.5, 8.5, 9.5}).p_two_sided, 0.037109375);
  SignedRank none = wilcoxon_signed_rank({0, 0});
  EXPECT_EQ(none.n, 0u);
  EXPECT_DOUBLE_EQ(none.p_two_sided, 1.0);
}

TEST(SignedRank, NormalApproximationWithTies) {
  // |d| = 1, 1 tie: W+ = 73 of 78, var = 12*13*25/24 - (2^3 - 2)/48 = 162.375,
  // z = (73 - 39 - 0.5) / sqrt(162.375); scipy.stats.wilcoxon(d, correction=True, method='approx')
  // gives p = 0.008564453376897097.
  SignedRank t = wilcoxon_signed_rank({1, 1, 2, 3, -4, 5, 6, 7, 8, 9, 10, 11});
  EXPECT_FALSE(t.exact);
  EXPECT_DOUBLE_EQ(t.w_plus, 73.0);
  EXPECT_NEAR(t.p_two_sided, 0.008564453376897097, 1e-12);
}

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
// (mean response 1, all different so that no two ratios tie).
const std::vector<double> kResponses = {0.8, 0.85, 0.9, 0.95, 0.98, 0.99, 1.01, 1.02, 1.05, 1.1, 1.15, 1.2};

TEST(CompareSuite, AcrossStatesAnUnchangedSuiteIsUnchanged) {
  const RunData base = suite_run(std::vector<double>(15, 1.0), kResponses, 1.0);
  const Comparison c = compare_runs(base, suite_run(std::vector<double>(15, 1.4), kResponses, 1.0), {});
  EXPECT_EQ(c.unreliable, 12u);  // no common state: every case only judged past its wide margin
  EXPECT_EQ(c.suite.cases, 12u);
  EXPECT_NEAR(c.suite.ratio, 1.0, 0.005);  // 1.4^(mean response - 1) = 1
  EXPECT_NEAR(c.suite.calibration_ratio, 1.4, 1e-9);
  EXPECT_NE(c.suite.verdict, Verdict::Regression);
  EXPECT_FALSE(c.any_regression());
}

TEST(CompareSuite, AcrossStatesEveryCaseEightPercentSlowerIsASuiteRegression) {
  const RunData base = suite_run(std::vector<double>(15, 1.0), kResponses, 1.0);
  for (double state : {1.4, 0.7}) {  // the new run in a slower, then in a faster state
    const Comparison c = compare_runs(base, suite_run(std::vector<double>(15, state), kResponses, 1.08), {});
    EXPECT_EQ(c.regressions, 0u) << state;  // each case alone stays inside its margin of 1.05 c
    EXPECT_EQ(c.suite.verdict, Verdict::Regression) << state;
    EXPECT_NEAR(c.suite.ratio, 1.08, 0.005) << state;
    EXPECT_NEAR(c.suite.raw_ratio, 1.08 * state, 0.01) << state;  // the raw ratio carries the state change
    // All twelve log ratios positive: 2 / 2^12, tested last in Holm's family of 13, at alpha itself.
    EXPECT_DOUBLE_EQ(c.suite.p_value, 2.0 / 4096.0) << state;
    EXPECT_DOUBLE_EQ(c.suite.alpha_used, 0.01) << state;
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
  EXPECT_NE(c.suite.note.find("7 tested cases, fewer than 8"), std::string::npos) << c.suite.note;
  EXPECT_FALSE(c.any_regression());
}

}  // namespace
}  // namespace shadebench
