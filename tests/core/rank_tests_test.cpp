// The rank tests against exact values enumerated by an independent brute-force script (every
// permutation or sign assignment, Python itertools; values below) and against published tables of the
// Hodges-Lehmann intervals (Hollander and Wolfe, Nonparametric Statistical Methods, tables A.4, A.6).
#include <gtest/gtest.h>

#include <cmath>

#include "harness/core/rank_tests.h"

namespace shadebench {
namespace {

TEST(MannWhitney, ExactWithoutTies) {
  RankTest t = mann_whitney({1, 2, 3}, {4, 5, 6});
  EXPECT_TRUE(t.exact);
  EXPECT_EQ(t.statistic, 0.0);
  EXPECT_NEAR(t.p_two_sided, 0.1, 1e-12);  // 2 of the 20 arrangements are this extreme
  t = mann_whitney({0.1, 0.5, 0.9, 1.3}, {0.7, 1.1, 1.5, 1.9, 2.3});
  EXPECT_EQ(t.statistic, 3.0);
  EXPECT_NEAR(t.p_two_sided, 0.1111111111111111, 1e-12);
}

TEST(MannWhitney, ExactWithTiesUsesTheMidranks) {
  RankTest t = mann_whitney({1, 2, 2, 3, 5}, {2, 3, 4, 6, 6, 7});
  EXPECT_TRUE(t.exact);
  EXPECT_EQ(t.statistic, 5.5);
  EXPECT_NEAR(t.p_two_sided, 0.09090909090909091, 1e-12);
}

TEST(MannWhitney, NormalApproximationForLargeSamples) {
  std::vector<double> a, b;
  for (int i = 0; i < 40; ++i) a.push_back(i), b.push_back(i + 20.5);
  RankTest t = mann_whitney(a, b);
  EXPECT_FALSE(t.exact);
  // U counts the pairs with a_i > b_j, i.e. i > j + 20.5: 1 + 2 + ... + 19 = 190; no ties, so the
  // variance is 40 * 40 * 81 / 12 about the mean 800.
  EXPECT_EQ(t.statistic, 190.0);
  const double z = (std::abs(190.0 - 800.0) - 0.5) / std::sqrt(1600.0 * 81.0 / 12.0);
  EXPECT_NEAR(t.p_two_sided, 2.0 * (1.0 - normal_cdf(z)), 1e-12);
}

TEST(WilcoxonSignedRank, ExactWithoutTies) {
  RankTest t = wilcoxon_signed_rank({0.5, 1, 1.5, 2, 2.5});
  EXPECT_TRUE(t.exact);
  EXPECT_EQ(t.statistic, 15.0);
  EXPECT_NEAR(t.p_two_sided, 0.0625, 1e-12);  // 2 of 32 sign assignments
  t = wilcoxon_signed_rank({0.3, -0.1, 0.7, 1.2, -0.4, 0.9, 1.5, 0.2});
  EXPECT_EQ(t.statistic, 31.0);
  EXPECT_NEAR(t.p_two_sided, 0.078125, 1e-12);
}

TEST(WilcoxonSignedRank, DropsZerosAndHandlesTiedMagnitudes) {
  RankTest t = wilcoxon_signed_rank({1, -1, 2, 2, 3, -0.5, 4, 0});
  EXPECT_EQ(t.n, 7u);
  EXPECT_EQ(t.statistic, 24.5);
  EXPECT_NEAR(t.p_two_sided, 0.09375, 1e-12);
  EXPECT_EQ(wilcoxon_signed_rank({0, 0}).p_two_sided, 1.0);
}

TEST(SmallestP, IsTheMostExtremeArrangement) {
  EXPECT_NEAR(smallest_p_paired(13), 2.0 / 8192.0, 1e-15);       // all 13 differences one way
  EXPECT_NEAR(smallest_p_unpaired(8, 8), 2.0 / 12870.0, 1e-15);  // 2 / C(16, 8)
  // Holm over 25 tests at 0.01 starts at 4e-4: 13 pairs reach it, 12 do not; 8 a side do, 7 do not.
  EXPECT_LT(smallest_p_paired(13), 0.01 / 25);
  EXPECT_GT(smallest_p_paired(12), 0.01 / 25);
  EXPECT_LT(smallest_p_unpaired(8, 8), 0.01 / 25);
  EXPECT_GT(smallest_p_unpaired(7, 7), 0.01 / 25);
  // An exact test really reaches it.
  EXPECT_NEAR(wilcoxon_signed_rank({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13}).p_two_sided, smallest_p_paired(13), 1e-15);
}

TEST(HodgesLehmann, PairedIntervalFromTheWalshAverages) {
  // n = 10: the 95% interval runs from the 9th smallest to the 9th largest of the 55 Walsh averages.
  const std::vector<double> d = {0.3, -0.1, 0.7, 1.2, -0.4, 0.9, 1.5, 0.2, 0.05, 0.6};
  ShiftEstimate s = hodges_lehmann_paired(d);
  EXPECT_NEAR(s.estimate, 0.475, 1e-12);
  EXPECT_NEAR(s.lo, 0.05, 1e-12);
  EXPECT_NEAR(s.hi, 0.9, 1e-12);
  // Too few differences for 95%: unbounded (n = 5 reaches at best 2 / 32 = 6.25%).
  s = hodges_lehmann_paired({1, 2, 3, 4, 5});
  EXPECT_TRUE(std::isinf(s.lo) && std::isinf(s.hi));
}

TEST(HodgesLehmann, TwoSampleIntervalFromThePairwiseDifferences) {
  // m = n = 8: the 14th smallest and the 14th largest of the 64 differences.
  const std::vector<double> a = {1.0, 1.3, 0.8, 1.1, 0.9, 1.2, 1.05, 0.95}, b = {1.4, 1.2, 1.6, 1.35, 1.5, 1.1, 1.45, 1.3};
  ShiftEstimate s = hodges_lehmann(a, b);
  EXPECT_NEAR(s.estimate, 0.325, 1e-12);
  EXPECT_NEAR(s.lo, 0.15, 1e-12);
  EXPECT_NEAR(s.hi, 0.5, 1e-12);
}

TEST(Holm, StepsDownUntilOneFails) {
  std::vector<double> levels;
  // m = 4, sorted: 0.001 <= 0.01/4 and 0.003 <= 0.01/3 pass, 0.006 > 0.01/2 stops, and 0.5 with it.
  const std::vector<bool> r = holm({0.006, 0.001, 0.5, 0.003}, 0.01, &levels);
  EXPECT_EQ(r, (std::vector<bool>{false, true, false, true}));
  EXPECT_NEAR(levels[1], 0.0025, 1e-15);
  EXPECT_NEAR(levels[3], 0.01 / 3, 1e-15);
  EXPECT_NEAR(levels[0], 0.005, 1e-15);
  EXPECT_NEAR(levels[2], 0.01, 1e-15);
}

}  // namespace
}  // namespace shadebench
