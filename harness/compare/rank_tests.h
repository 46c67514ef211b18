#pragma once
// Two-sample statistics for `compare`: the Mann-Whitney U test (exact for small samples without ties,
// else the normal approximation with tie and continuity corrections) and the Hodges-Lehmann estimate of
// a shift with its distribution-free confidence interval.
#include <vector>

namespace shadebench {

struct MannWhitney {
  double u1 = 0;       // R1 - n1 (n1 + 1) / 2, for the first sample
  double u = 0;        // min(U1, n1 n2 - U1)
  double p_two_sided = 1;
  bool exact = false;  // exact null distribution (n1, n2 <= 10, no ties)
};
// Throws std::invalid_argument for an empty sample.
MannWhitney mann_whitney(const std::vector<double>& a, const std::vector<double>& b);

struct ShiftEstimate {
  double estimate = 0, lo = 0, hi = 0;  // of b - a (location shift), 95% by default
};
// Median of all pairwise differences b_j - a_i, with the interval from their order statistics at the
// Mann-Whitney critical value (normal approximation).
ShiftEstimate hodges_lehmann(const std::vector<double>& a, const std::vector<double>& b, double confidence = 0.95);
// The same on the logs of positive samples: exp of its numbers is the ratio b/a and its interval.
ShiftEstimate hodges_lehmann_log(const std::vector<double>& a, const std::vector<double>& b, double confidence = 0.95);

double normal_cdf(double z);
double normal_quantile(double p);  // inverse of normal_cdf, p in (0, 1)

}  // namespace shadebench
