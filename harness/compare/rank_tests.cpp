#include "harness/compare/rank_tests.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace shadebench {

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

double normal_quantile(double p) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("normal_quantile: p outside (0, 1)");
  // Bisection on the CDF: plenty fast for the few calls compare makes, and exact to 1e-12.
  double lo = -40.0, hi = 40.0;
  for (int i = 0; i < 200; ++i) {
    double mid = 0.5 * (lo + hi);
    (normal_cdf(mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

MannWhitney mann_whitney(const std::vector<double>& a, const std::vector<double>& b) {
  const size_t n1 = a.size(), n2 = b.size(), n = n1 + n2;
  if (n1 == 0 || n2 == 0) throw std::invalid_argument("Mann-Whitney: empty sample");
  // Rank the pooled values, average ranks for ties.
  std::vector<std::pair<double, int>> pooled;
  for (double v : a) pooled.push_back({v, 0});
  for (double v : b) pooled.push_back({v, 1});
  std::sort(pooled.begin(), pooled.end());
  double r1 = 0.0, tie_term = 0.0;
  bool ties = false;
  for (size_t i = 0; i < n;) {
    size_t j = i;
    while (j < n && pooled[j].first == pooled[i].first) ++j;
    double rank = 0.5 * (static_cast<double>(i + 1) + static_cast<double>(j));  // mean of ranks i+1..j
    double t = static_cast<double>(j - i);
    if (t > 1) ties = true, tie_term += t * t * t - t;
    for (size_t k = i; k < j; ++k)
      if (pooled[k].second == 0) r1 += rank;
    i = j;
  }
  MannWhitney m;
  m.u1 = r1 - static_cast<double>(n1) * (n1 + 1) / 2.0;
  const double nn = static_cast<double>(n1) * n2;
  m.u = std::min(m.u1, nn - m.u1);
  if (n1 <= 10 && n2 <= 10 && !ties) {
    // Exact: count the arrangements with U <= u (number of ways c(k, i, j) to get U = k from i and j).
    const int un = static_cast<int>(nn);
    std::vector<std::vector<std::vector<double>>> c(n1 + 1, std::vector<std::vector<double>>(n2 + 1, std::vector<double>(un + 1, 0.0)));
    for (size_t i = 0; i <= n1; ++i)
      for (size_t j = 0; j <= n2; ++j)
        for (int k = 0; k <= un; ++k) {
          if (i == 0 || j == 0) {
            c[i][j][k] = k == 0 ? 1.0 : 0.0;
            continue;
          }
          // The largest value belongs to the first sample (adds j to U) or to the second.
          double v = c[i][j - 1][k];
          if (k >= static_cast<int>(j)) v += c[i - 1][j][k - static_cast<int>(j)];
          c[i][j][k] = v;
        }
    double total = 0.0, tail = 0.0;
    for (int k = 0; k <= un; ++k) {
      total += c[n1][n2][k];
      if (k <= static_cast<int>(std::floor(m.u + 1e-9))) tail += c[n1][n2][k];
    }
    m.p_two_sided = std::min(1.0, 2.0 * tail / total);
    m.exact = true;
    return m;
  }
  const double mean = nn / 2.0;
  const double var = nn / 12.0 * ((n + 1.0) - tie_term / (static_cast<double>(n) * (n - 1.0)));
  if (var <= 0.0) {
    m.p_two_sided = 1.0;  // every value equal
    return m;
  }
  double z = (std::abs(m.u1 - mean) - 0.5) / std::sqrt(var);  // continuity correction
  m.p_two_sided = std::min(1.0, 2.0 * (1.0 - normal_cdf(std::max(z, 0.0))));
  return m;
}

ShiftEstimate hodges_lehmann(const std::vector<double>& a, const std::vector<double>& b, double confidence) {
  if (a.empty() || b.empty()) throw std::invalid_argument("Hodges-Lehmann: empty sample");
  std::vector<double> d;
  d.reserve(a.size() * b.size());
  for (double x : a)
    for (double y : b) d.push_back(y - x);
  std::sort(d.begin(), d.end());
  const size_t m = d.size();
  ShiftEstimate s;
  s.estimate = m % 2 ? d[m / 2] : 0.5 * (d[m / 2 - 1] + d[m / 2]);
  const double n1 = static_cast<double>(a.size()), n2 = static_cast<double>(b.size());
  const double z = normal_quantile(0.5 + confidence / 2.0);
  double k = std::floor(n1 * n2 / 2.0 - z * std::sqrt(n1 * n2 * (n1 + n2 + 1.0) / 12.0));
  size_t lo = static_cast<size_t>(std::max(0.0, k)), hi = m - 1 - lo;
  if (lo >= m) lo = 0, hi = m - 1;
  s.lo = d[lo];
  s.hi = d[std::max(lo, hi)];
  return s;
}

ShiftEstimate hodges_lehmann_log(const std::vector<double>& a, const std::vector<double>& b, double confidence) {
  std::vector<double> la, lb;
  for (double v : a) la.push_back(std::log(v));
  for (double v : b) lb.push_back(std::log(v));
  return hodges_lehmann(la, lb, confidence);
}

}  // namespace shadebench
