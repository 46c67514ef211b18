// compare: the rank statistics against hand-worked values, and the verdicts on synthetic run data.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "harness/app/compare/comparison.h"
#include "harness/core/rank_tests.h"
#include "harness/core/atomic_file.h"
#include "tests/test_support.h"

namespace shadebench {
namespace {

TEST(MannWhitney, ExactSmallSamplesWithoutTies) {
  // {1,2,3} vs {4,5,6}: R1 = 6, U1 = 6 - 3*4/2 = 0; of the C(6,3) = 20 equally likely arrangements one
  // has U = 0, so the two-sided p = 2/20 = 0.1.
  MannWhitney m = mann_whitney({1, 2, 3}, {4, 5, 6});
  EXPECT_TRUE(m.exact);
  EXPECT_DOUBLE_EQ(m.u1, 0.0);
  EXPECT_DOUBLE_EQ(m.p_two_sided, 0.1);
  // {1,3,5} vs {2,4,6}: R1 = 9, U1 = 3; the null frequencies of U = 0..3 for n1 = n2 = 3 are
  // 1, 1, 2, 3 (of 20), so P(U <= 3) = 7/20 and p = 0.7.
  MannWhitney k = mann_whitney({1, 3, 5}, {2, 4, 6});
  EXPECT_DOUBLE_EQ(k.u, 3.0);
  EXPECT_DOUBLE_EQ(k.p_two_sided, 0.7);
  // Published critical value (tables of the Mann-Whitney U, two-sided alpha = 0.05, n1 = n2 = 8): 13.
  // U counts the pairs a_i > b_j: with a = 0..7, b = {0.5, 1.5, large...} gives 7 + 6 = 13, and
  // b = {0.5, 0.6, large...} gives 7 + 7 = 14.
  const std::vector<double> a = {0, 1, 2, 3, 4, 5, 6, 7};
  MannWhitney u13 = mann_whitney(a, {0.5, 1.5, 100, 101, 102, 103, 104, 105});
  MannWhitney u14 = mann_whitney(a, {0.5, 0.6, 100, 101, 102, 103, 104, 105});
  EXPECT_TRUE(u13.exact);
  EXPECT_DOUBLE_EQ(u13.u, 13.0);
  EXPECT_DOUBLE_EQ(u14.u, 14.0);
  EXPECT_LE(u13.p_two_sided, 0.05);
  EXPECT_GT(u14.p_two_sided, 0.05);
}

TEST(MannWhitney, NormalApproximationWithTies) {
  // {1,2,2,3} vs {2,3,4,5}: average ranks 1, 3, 3, 5.5 for the first sample, R1 = 12.5, U1 = 2.5.
  // Ties: a group of three 2s and two 3s, sum(t^3 - t) = 24 + 6 = 30;
  // var = 16/12 (9 - 30 / 56) = 11.2857, z = (|2.5 - 8| - 0.5) / sqrt(var) = 1.488351,
  // p = 2 (1 - Phi(z)) = 0.1366582 (computed with math.erfc, independently).
  MannWhitney m = mann_whitney({1, 2, 2, 3}, {2, 3, 4, 5});
  EXPECT_FALSE(m.exact);
  EXPECT_DOUBLE_EQ(m.u1, 2.5);
  EXPECT_NEAR(m.p_two_sided, 0.1366582477381475, 1e-9);
  EXPECT_DOUBLE_EQ(mann_whitney({2, 2, 2}, {2, 2, 2}).p_two_sided, 1.0);
  EXPECT_THROW(mann_whitney({}, {1}), std::invalid_argument);
}

TEST(HodgesLehmann, MedianOfPairwiseDifferences) {
  // b - a pairwise for {1,2,3} and {4,5,7}: 3,4,6, 2,3,5, 1,2,4 -> sorted 1,2,2,3,3,4,4,5,6: median 3.
  ShiftEstimate s = hodges_lehmann({1, 2, 3}, {4, 5, 7});
  EXPECT_DOUBLE_EQ(s.estimate, 3.0);
  EXPECT_LE(s.lo, 3.0);
  EXPECT_GE(s.hi, 3.0);
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-9);
}

// --- Synthetic runs ---------------------------------------------------------------------------
// Deterministic noise: a fixed sequence of factors in [1 - a, 1 + a].
double noise(int i, double amplitude) { return 1.0 + amplitude * std::sin(i * 12.9898 + 78.233 * std::sin(i * 0.7)); }

struct Spec {
  std::string id;
  double ms;              // median frame time
  double rmse = 0.01;
  int nan = 0;
};

RunData make_run(const std::vector<Spec>& cases, int rounds, double calibration_ms, int seed,
                 const std::string& renderer = "llvmpipe (LLVM 15.0.6, 256 bits)") {
  RunData r;
  r.dir = "synthetic";
  r.meta = {{"gl", {{"renderer", renderer}, {"version", "4.5 (Core Profile) Mesa 22.3.6"}}}};
  r.results.header = {"case", "scene", "triangles", "lights", "variant", "width", "height", "backend", "color_format",
                      "status", "interior_rmse", "nan_pixels", "inf_pixels"};
  r.results.rows.push_back({"calibration", "calibration", "20449", "0", "calibration", "640", "360", "egl", "rgba8", "ok", "", "", ""});
  int k = seed * 1000;
  for (int round = 1; round <= rounds; ++round)
    for (int f = 0; f < 5; ++f) r.frames["calibration"].push_back({static_cast<uint32_t>(round), 0, calibration_ms * noise(k++, 0.03)});
  for (const auto& c : cases) {
    r.results.rows.push_back({c.id, "spheres", "1008", "1", c.id, "640", "360", "egl", "rgba8", "ok", std::to_string(c.rmse),
                              std::to_string(c.nan), "0"});
    for (int round = 1; round <= rounds; ++round)
      for (int f = 0; f < 5; ++f) r.frames[c.id].push_back({static_cast<uint32_t>(round), 0, c.ms * noise(k++, 0.03)});
  }
  return r;
}

const CaseComparison& only(const Comparison& c) {
  EXPECT_EQ(c.cases.size(), 1u);
  return c.cases.at(0);
}

TEST(Compare, IdenticalSamplesAreUnchanged) {
  RunData a = make_run({{"pixel", 10.0}}, 30, 2.0, 1);
  Comparison c = compare_runs(a, a, {});
  EXPECT_EQ(only(c).verdict, Verdict::Unchanged);
  EXPECT_DOUBLE_EQ(only(c).ratio, 1.0);
  EXPECT_FALSE(c.any_regression());
}

TEST(Compare, TwentyPercentSlowerWithThirtySamplesIsARegression) {
  Comparison c = compare_runs(make_run({{"pixel", 10.0}}, 30, 2.0, 1), make_run({{"pixel", 12.0}}, 30, 2.0, 2), {});
  EXPECT_EQ(only(c).verdict, Verdict::Regression);
  EXPECT_NEAR(only(c).ratio, 1.2, 0.02);
  EXPECT_LT(only(c).p_value, 1e-6);
  EXPECT_LT(only(c).ratio_lo, only(c).ratio);
  EXPECT_GT(only(c).ratio_hi, only(c).ratio);
  EXPECT_TRUE(c.any_regression());
  Comparison faster = compare_runs(make_run({{"pixel", 12.0}}, 30, 2.0, 1), make_run({{"pixel", 10.0}}, 30, 2.0, 2), {});
  EXPECT_EQ(only(faster).verdict, Verdict::Improvement);
}

TEST(Compare, TwoPercentSlowerIsNotARegression) {
  Comparison c = compare_runs(make_run({{"pixel", 10.0}}, 30, 2.0, 1), make_run({{"pixel", 10.2}}, 30, 2.0, 2), {});
  EXPECT_NE(only(c).verdict, Verdict::Regression);
  EXPECT_FALSE(c.any_regression());
}

TEST(Compare, TinySamplesAreUnreliable) {
  Comparison c = compare_runs(make_run({{"pixel", 10.0}}, 3, 2.0, 1), make_run({{"pixel", 20.0}}, 3, 2.0, 2), {});
  EXPECT_EQ(only(c).verdict, Verdict::Unreliable);
  EXPECT_FALSE(c.any_regression());
}

TEST(Compare, MachineDriftCancelsButOneSlowCaseDoesNot) {
  RunData base = make_run({{"pixel", 10.0}, {"vertex", 5.0}}, 30, 2.0, 1);
  // Everything, calibration included, 30% slower: the machine, not the code.
  Comparison drift = compare_runs(base, make_run({{"pixel", 13.0}, {"vertex", 6.5}}, 30, 2.6, 2), {});
  EXPECT_FALSE(drift.any_regression());
  EXPECT_NEAR(drift.calibration_ratio, 1.3, 0.02);
  for (const auto& k : drift.cases) EXPECT_NEAR(k.raw_ratio, 1.3, 0.03) << k.case_id;
  // By default no round of one run ran in the other's machine state: unreliable, not judged. Keeping
  // every round (infinite state tolerance) divides by the calibration ratio: unchanged.
  for (const auto& k : drift.cases) EXPECT_EQ(k.verdict, Verdict::Unreliable) << k.case_id;
  CompareOptions every_round;
  every_round.state_tolerance = std::numeric_limits<double>::infinity();
  Comparison divided = compare_runs(base, make_run({{"pixel", 13.0}, {"vertex", 6.5}}, 30, 2.6, 2), every_round);
  for (const auto& k : divided.cases) {
    EXPECT_EQ(k.verdict, Verdict::Unchanged) << k.case_id;
    EXPECT_NEAR(k.ratio, 1.0, 0.03) << k.case_id;
  }
  // The same slowdown of one case alone is a regression.
  Comparison one = compare_runs(base, make_run({{"pixel", 13.0}, {"vertex", 5.0}}, 30, 2.0, 2), {});
  EXPECT_EQ(one.regressions, 1u);
  for (const auto& k : one.cases) EXPECT_EQ(k.verdict, k.case_id == "pixel" ? Verdict::Regression : Verdict::Unchanged);
  // Without calibration the uniform drift is (wrongly, but as asked) a regression.
  CompareOptions raw;
  raw.calibrate = false;
  EXPECT_EQ(compare_runs(base, make_run({{"pixel", 13.0}, {"vertex", 6.5}}, 30, 2.6, 2), raw).regressions, 2u);
}

TEST(Compare, QualityIsGatedWhateverTheTime) {
  RunData base = make_run({{"pixel", 10.0, 0.010}}, 30, 2.0, 1);
  Comparison worse = compare_runs(base, make_run({{"pixel", 10.0, 0.0102}}, 30, 2.0, 2), {});
  EXPECT_TRUE(only(worse).quality_regression);  // +2% interior RMSE
  EXPECT_TRUE(worse.any_regression());
  Comparison same = compare_runs(base, make_run({{"pixel", 10.0, 0.01005}}, 30, 2.0, 2), {});
  EXPECT_FALSE(only(same).quality_regression);  // +0.5%
  Comparison nan = compare_runs(base, make_run({{"pixel", 10.0, 0.010, 3}}, 30, 2.0, 2), {});
  EXPECT_TRUE(only(nan).quality_regression);
  EXPECT_NE(only(nan).quality_note.find("nan_pixels 0 -> 3"), std::string::npos);
}

TEST(Compare, ListsCasesPresentOnOneSideOnly) {
  Comparison c = compare_runs(make_run({{"pixel", 10.0}, {"simple", 3.0}}, 9, 2.0, 1), make_run({{"pixel", 10.0}, {"lightmap", 4.0}}, 9, 2.0, 2), {});
  EXPECT_EQ(c.only_in_baseline, (std::vector<std::string>{"simple"}));
  EXPECT_EQ(c.only_in_new, (std::vector<std::string>{"lightmap"}));
}

void write_run(const RunData& r, const std::string& dir) {
  std::filesystem::create_directories(dir);
  write_file_atomic(dir + "/meta.json", r.meta.dump());
  write_file_atomic(dir + "/results.csv", to_csv(r.results));
  CsvTable f;
  f.header = {"case", "round", "frame", "ms"};
  for (const auto& [id, frames] : r.frames)
    for (const auto& s : frames) f.rows.push_back({id, std::to_string(s.round), std::to_string(s.frame), format_number(s.ms)});
  write_file_atomic(dir + "/frames.csv", to_csv(f));
}

TEST(CompareCli, ExitStatusesAndTheRendererGuard) {
  std::string d = test::temp_dir("comparecli");
  write_run(make_run({{"pixel", 10.0}}, 12, 2.0, 1), d + "/base");
  write_run(make_run({{"pixel", 10.0}}, 12, 2.0, 2), d + "/same");
  write_run(make_run({{"pixel", 13.0}}, 12, 2.0, 2), d + "/slow");
  write_run(make_run({{"pixel", 10.0}}, 12, 2.0, 2, "NVIDIA H100"), d + "/gpu");
  auto same = test::run_shadebench("compare " + d + "/base " + d + "/same --json " + d + "/c.json");
  EXPECT_EQ(same.exit_status, 0) << same.err;
  EXPECT_NE(same.out.find("geometric mean ratio"), std::string::npos);
  EXPECT_NE(test::read_file(d + "/c.json").find("\"verdict\": \"unchanged\""), std::string::npos);
  write_run(make_run({{"pixel", 10.0}}, 12, 2.0, 3), d + "/base2");
  auto pooled = test::run_shadebench("compare " + d + "/base " + d + "/base2 " + d + "/same");
  EXPECT_EQ(pooled.exit_status, 0) << pooled.err;
  EXPECT_NE(pooled.out.find("/base, " + d + "/base2"), std::string::npos) << pooled.out;
  EXPECT_NE(pooled.out.find(" 24/24 12/12 "), std::string::npos) << pooled.out;  // both baselines' 12 rounds
  auto slow = test::run_shadebench("compare " + d + "/base " + d + "/slow");
  EXPECT_EQ(slow.exit_status, 1) << slow.out;
  EXPECT_NE(slow.out.find("REGRESSION"), std::string::npos);
  auto gpu = test::run_shadebench("compare " + d + "/base " + d + "/gpu");
  EXPECT_EQ(gpu.exit_status, 2);
  EXPECT_NE(gpu.err.find("the renderer differs"), std::string::npos) << gpu.err;
  EXPECT_EQ(test::run_shadebench("compare " + d + "/base " + d + "/gpu --allow-renderer-change").exit_status, 0);
  // A run pinned to one CPU (llvmpipe without worker threads) against one on two: refused.
  RunData one_cpu = make_run({{"pixel", 10.0}}, 12, 2.0, 2), two_cpus = make_run({{"pixel", 10.0}}, 12, 2.0, 1);
  one_cpu.meta["cpu"] = {{"cores", 2}, {"affinity", "1"}};
  two_cpus.meta["cpu"] = {{"cores", 2}, {"affinity", "0-1"}};
  write_run(one_cpu, d + "/one_cpu");
  write_run(two_cpus, d + "/two_cpus");
  auto cpus = test::run_shadebench("compare " + d + "/two_cpus " + d + "/one_cpu");
  EXPECT_EQ(cpus.exit_status, 2);
  EXPECT_NE(cpus.err.find("different numbers of CPUs: 2 in " + d + "/two_cpus, 1 in " + d + "/one_cpu"), std::string::npos) << cpus.err;
  EXPECT_EQ(test::run_shadebench("compare " + d + "/two_cpus " + d + "/one_cpu --allow-cpu-change").exit_status, 0);
  // --response: a missing or malformed file is bad input; fit-response needs 6 runs with the dense calibration.
  auto no_model = test::run_shadebench("compare " + d + "/base " + d + "/same --response " + d + "/none.json");
  EXPECT_EQ(no_model.exit_status, 2);
  EXPECT_NE(no_model.err.find("--response: cannot read '" + d + "/none.json'"), std::string::npos) << no_model.err;
  auto few = test::run_shadebench("fit-response " + d + "/r.json " + d + "/base " + d + "/same");
  EXPECT_EQ(few.exit_status, 2);
  EXPECT_NE(few.err.find("fit-response: needs at least 6 runs, got 2"), std::string::npos) << few.err;
  auto undense = test::run_shadebench("fit-response " + d + "/r.json " + d + "/base " + d + "/same " + d + "/slow " + d +
                                      "/base2 " + d + "/base " + d + "/same");
  EXPECT_EQ(undense.exit_status, 2);
  EXPECT_NE(undense.err.find(d + "/base has no calibration-dense frames"), std::string::npos) << undense.err;
  EXPECT_FALSE(std::filesystem::exists(d + "/r.json"));
  auto missing = test::run_shadebench("compare " + d + "/base " + d + "/nope");
  EXPECT_EQ(missing.exit_status, 2);
  EXPECT_NE(missing.err.find("no such run folder"), std::string::npos);
  std::ofstream(d + "/same/frames.csv") << "case,round,frame,ms\npixel,1,0\n";
  auto broken = test::run_shadebench("compare " + d + "/base " + d + "/same");
  EXPECT_EQ(broken.exit_status, 2);
  EXPECT_NE(broken.err.find("frames.csv"), std::string::npos) << broken.err;
}

}  // namespace
}  // namespace shadebench

namespace shadebench {
namespace {
TEST(Compare, HolmCorrectionTestsTheSmallestPValueAtAlphaOverM) {
  // Three cases, one slowed by 20%: the corrected level of the first tested case is alpha / 3.
  RunData base = make_run({{"a", 10.0}, {"b", 5.0}, {"c", 7.0}}, 12, 2.0, 1);
  Comparison c = compare_runs(base, make_run({{"a", 12.0}, {"b", 5.0}, {"c", 7.0}}, 12, 2.0, 2), {});
  ASSERT_EQ(c.cases.size(), 3u);
  for (const auto& k : c.cases) {
    if (k.case_id == "a") {
      EXPECT_EQ(k.verdict, Verdict::Regression);
      EXPECT_DOUBLE_EQ(k.alpha_used, 0.01 / 3);
    } else {
      EXPECT_EQ(k.verdict, Verdict::Unchanged);
    }
  }
}
}  // namespace
}  // namespace shadebench
