#include "harness/core/stats.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace shadebench {

double quantile_type7(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) throw std::invalid_argument("quantile of an empty sample");
  double h = (static_cast<double>(sorted.size()) - 1.0) * p;
  size_t lo = static_cast<size_t>(std::floor(h));
  size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

RankInterval median_ci_ranks(size_t n, double confidence) {
  // P(B <= k) for B ~ Binomial(n, 1/2), accumulated in log space so that n in the millions is fine.
  const double log_half_n = static_cast<double>(n) * std::log(0.5);
  const double lgn = std::lgamma(static_cast<double>(n) + 1.0);
  double cdf = 0.0;  // P(B <= l - 1)
  RankInterval best;
  for (size_t l = 1; 2 * l <= n + 1; ++l) {
    double k = static_cast<double>(l - 1);
    cdf += std::exp(lgn - std::lgamma(k + 1.0) - std::lgamma(static_cast<double>(n) - k + 1.0) + log_half_n);
    double coverage = 1.0 - 2.0 * cdf;
    if (coverage < confidence) break;
    best = {l, n + 1 - l, coverage};
  }
  return best;
}

Summary summarize(std::vector<double> x) {
  if (x.empty()) throw std::invalid_argument("summary of an empty sample");
  std::sort(x.begin(), x.end());
  Summary s;
  s.n = x.size();
  s.min = x.front();
  s.max = x.back();
  s.median = quantile_type7(x, 0.5);
  s.p95 = quantile_type7(x, 0.95);
  s.p99 = quantile_type7(x, 0.99);
  s.mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(s.n);
  if (s.n > 1) {
    double ss = 0.0;
    for (double v : x) ss += (v - s.mean) * (v - s.mean);
    s.stddev = std::sqrt(ss / static_cast<double>(s.n - 1));
  }
  s.cv = s.mean != 0.0 ? s.stddev / s.mean : 0.0;
  RankInterval r = median_ci_ranks(s.n, 0.95);
  if (r.lo == 0) {
    s.ci_lo = s.ci_hi = std::numeric_limits<double>::quiet_NaN();
  } else {
    s.ci_lo = x[r.lo - 1];
    s.ci_hi = x[r.hi - 1];
    s.ci_coverage = r.coverage;
  }
  double q1 = quantile_type7(x, 0.25), q3 = quantile_type7(x, 0.75), iqr = q3 - q1;
  for (double v : x) s.outliers += (v < q1 - 1.5 * iqr || v > q3 + 1.5 * iqr);
  return s;
}

double log_spread(const std::vector<double>& v) {
  if (v.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  double mean = 0, ss = 0;
  for (double x : v) mean += std::log(x) / static_cast<double>(v.size());
  for (double x : v) ss += (std::log(x) - mean) * (std::log(x) - mean);
  return std::sqrt(ss / static_cast<double>(v.size() - 1));
}

}  // namespace shadebench
