#pragma once
// Distribution-free two-sample and paired statistics for `compare` (docs/ci.md, The gate): the
// Mann-Whitney U test, the Wilcoxon signed-rank test, the Hodges-Lehmann estimates with their
// confidence intervals, and Holm's step-down correction. The tests are exact (the permutation
// distribution of the midranks, so ties are handled exactly) up to kExactLimit values, and use the
// normal approximation with tie and continuity corrections above.
#include <cstddef>
#include <vector>

namespace shadebench {

constexpr size_t kExactLimit = 60;  // pooled values (Mann-Whitney) or non-zero differences (signed-rank)

struct RankTest {
  double statistic = 0;  // U of the first sample, or W+ (the rank sum of the positive differences)
  double p_two_sided = 1;
  bool exact = false;
  size_t n = 0;  // values used: n1 + n2, or the non-zero differences
};

// Each throws std::invalid_argument for an empty sample or a NaN or infinite value.
RankTest mann_whitney(const std::vector<double>& a, const std::vector<double>& b);
// Differences of paired values; zeros are dropped (Wilcoxon's convention). An empty or all-zero input
// gives p = 1.
RankTest wilcoxon_signed_rank(const std::vector<double>& differences);

// The smallest two-sided p-value the exact tests can reach with these sample sizes: a test whose
// best case cannot pass a level can never judge at it.
double smallest_p_paired(size_t pairs);
double smallest_p_unpaired(size_t n1, size_t n2);

struct ShiftEstimate {
  double estimate = 0, lo = 0, hi = 0;  // lo, hi infinite when the samples are too small for the level
};
// Two-sample: the median of the pairwise differences b_j - a_i, with the distribution-free interval
// from the U distribution (Hollander and Wolfe, 2nd ed., 4.3).
ShiftEstimate hodges_lehmann(const std::vector<double>& a, const std::vector<double>& b, double confidence = 0.95);
// One-sample: the median of the Walsh averages (d_i + d_j) / 2, i <= j, with the interval from the
// signed-rank distribution (Hollander and Wolfe, 3.3).
ShiftEstimate hodges_lehmann_paired(const std::vector<double>& differences, double confidence = 0.95);

// Holm's step-down: the k-th smallest of m p-values is tested at alpha / (m - k + 1) until one fails.
// Returns which are rejected; `levels` (optional) receives the level each was tested at.
std::vector<bool> holm(const std::vector<double>& p, double alpha, std::vector<double>* levels = nullptr);

double normal_cdf(double z);
double normal_quantile(double p);  // inverse of normal_cdf, p in (0, 1)

}  // namespace shadebench
