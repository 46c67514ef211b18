#pragma once
// Frame-time statistics exactly as docs/design.md (Timing) defines them.
#include <cstddef>
#include <vector>

namespace shadebench {

struct Summary {
  size_t n = 0;
  double median = 0, mean = 0, min = 0, max = 0, p95 = 0, p99 = 0;
  double stddev = 0;  // sample standard deviation (n - 1); 0 for n < 2
  double cv = 0;      // stddev / mean
  // Distribution-free 95% confidence interval of the median from order statistics (binomial);
  // NaN when n is too small for any pair of order statistics to reach 95% (n < 6).
  double ci_lo = 0, ci_hi = 0;
  double ci_coverage = 0;  // the exact coverage of [ci_lo, ci_hi] (>= 0.95)
  size_t outliers = 0;     // Tukey: outside [Q1 - 1.5 IQR, Q3 + 1.5 IQR]; flagged, never dropped
};

// Percentile by linear interpolation between order statistics (Hyndman & Fan type 7, as R's default
// and numpy's "linear"); `sorted` ascending and non-empty, p in [0, 1].
double quantile_type7(const std::vector<double>& sorted, double p);

// 1-based ranks (l, u) of the order statistics bounding the median with coverage >= `confidence`:
// the largest l with P(l <= B) - ... i.e. 1 - 2 P(B <= l - 1) >= confidence for B ~ Binomial(n, 1/2),
// and u = n + 1 - l. Returns (0, 0) when no such l >= 1 exists.
struct RankInterval {
  size_t lo = 0, hi = 0;
  double coverage = 0;
};
RankInterval median_ci_ranks(size_t n, double confidence);

Summary summarize(std::vector<double> samples);  // samples non-empty

// The sample standard deviation of the logs of positive values (about their relative spread); NaN for
// fewer than 2.
double log_spread(const std::vector<double>& positive);

}  // namespace shadebench
