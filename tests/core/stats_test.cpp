// Frame-time statistics on samples with literal known answers (worked out by hand in the comments).
#include <gtest/gtest.h>

#include <cmath>

#include "harness/core/stats.h"

namespace shadebench {
namespace {

TEST(Stats, OneToTen) {
  Summary s = summarize({10, 9, 8, 7, 6, 5, 4, 3, 2, 1});  // unsorted on purpose
  EXPECT_EQ(s.n, 10u);
  EXPECT_DOUBLE_EQ(s.median, 5.5);
  EXPECT_DOUBLE_EQ(s.mean, 5.5);
  EXPECT_DOUBLE_EQ(s.min, 1);
  EXPECT_DOUBLE_EQ(s.max, 10);
  EXPECT_DOUBLE_EQ(s.p95, 9.55);  // type 7: h = 9 * 0.95 = 8.55 -> x[8] + 0.55 (x[9] - x[8]) = 9.55
  EXPECT_DOUBLE_EQ(s.p99, 9.91);
  EXPECT_NEAR(s.stddev, std::sqrt(82.5 / 9.0), 1e-12);  // sum of squares 82.5, n - 1 = 9
  EXPECT_NEAR(s.cv, std::sqrt(82.5 / 9.0) / 5.5, 1e-12);
  // Binomial(10, 1/2): P(B <= 1) = 11/1024, so ranks (2, 9) cover 1 - 22/1024 = 0.978515625;
  // (3, 8) would cover only 1 - 2 * 56/1024 = 0.890625.
  EXPECT_DOUBLE_EQ(s.ci_lo, 2);
  EXPECT_DOUBLE_EQ(s.ci_hi, 9);
  EXPECT_DOUBLE_EQ(s.ci_coverage, 0.978515625);
  EXPECT_EQ(s.outliers, 0u);
}

TEST(Stats, TukeyOutliersAreCountedNotDropped) {
  Summary s = summarize({1, 2, 3, 4, 5, 6, 7, 8, 9, 100});
  // Q1 = 3.25, Q3 = 7.75, IQR = 4.5: fences -3.5 and 14.5; only 100 lies outside.
  EXPECT_EQ(s.outliers, 1u);
  EXPECT_DOUBLE_EQ(s.max, 100);
  EXPECT_DOUBLE_EQ(s.median, 5.5);
}

TEST(Stats, MedianConfidenceRanksMatchThePublishedTable) {
  // Distribution-free 95% interval of the median (e.g. Conover, Practical Nonparametric Statistics,
  // table A3 / the binomial table): n = 100 -> order statistics 40 and 61; n = 20 -> 6 and 15.
  RankInterval r100 = median_ci_ranks(100, 0.95);
  EXPECT_EQ(r100.lo, 40u);
  EXPECT_EQ(r100.hi, 61u);
  RankInterval r20 = median_ci_ranks(20, 0.95);
  EXPECT_EQ(r20.lo, 6u);
  EXPECT_EQ(r20.hi, 15u);
  EXPECT_NEAR(r20.coverage, 1.0 - 2.0 * 0.020694732666015625, 1e-12);  // P(B <= 5) = 21700 / 2^20
  // n = 6: (1, 6) covers 1 - 2/64 = 0.96875; n = 5 cannot reach 95% (1 - 2/32 = 0.9375).
  EXPECT_EQ(median_ci_ranks(6, 0.95).lo, 1u);
  EXPECT_EQ(median_ci_ranks(5, 0.95).lo, 0u);
  // Large n runs fast and stays near n/2 -+ 0.98 sqrt(n).
  RankInterval big = median_ci_ranks(1000000, 0.95);
  EXPECT_NEAR(static_cast<double>(big.lo), 500000 - 980, 3);
}

TEST(Stats, TooFewSamplesHaveNoInterval) {
  Summary s = summarize({3, 1, 2});
  EXPECT_DOUBLE_EQ(s.median, 2);
  EXPECT_TRUE(std::isnan(s.ci_lo));
  EXPECT_EQ(s.ci_coverage, 0.0);
  Summary one = summarize({4.0});
  EXPECT_DOUBLE_EQ(one.stddev, 0.0);
  EXPECT_DOUBLE_EQ(one.p99, 4.0);
}

TEST(Stats, QuantileType7MatchesNumpyLinear) {
  // numpy.percentile([1, 3, 7, 15], [25, 50, 90], method="linear") = [2.5, 5.0, 12.6]
  std::vector<double> x = {1, 3, 7, 15};
  EXPECT_DOUBLE_EQ(quantile_type7(x, 0.25), 2.5);
  EXPECT_DOUBLE_EQ(quantile_type7(x, 0.5), 5.0);
  EXPECT_NEAR(quantile_type7(x, 0.9), 12.6, 1e-12);
}

}  // namespace
}  // namespace shadebench
