#include "harness/core/rank_tests.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace shadebench {
namespace {
// NaN breaks every ordering these tests sort by (a sort with NaN has no defined result): refused.
void require_finite(const std::vector<double>& v, const char* what) {
  for (double x : v)
    if (!std::isfinite(x)) throw std::invalid_argument(std::string(what) + ": a value is NaN or infinite");
}
constexpr double kInf = std::numeric_limits<double>::infinity();

// Midranks of `v` (1-based, ties averaged), doubled so that they are integers.
std::vector<long> doubled_midranks(const std::vector<double>& v) {
  std::vector<size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t i, size_t j) { return v[i] < v[j]; });
  std::vector<long> r(v.size());
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j < order.size() && v[order[j]] == v[order[i]]) ++j;
    for (size_t k = i; k < j; ++k) r[order[k]] = static_cast<long>(i + 1 + j);  // 2 x mean of ranks i+1..j
    i = j;
  }
  return r;
}

// sum(t^3 - t) over the tie groups of `v`.
double tie_term(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  double t3 = 0;
  for (size_t i = 0; i < v.size();) {
    size_t j = i;
    while (j < v.size() && v[j] == v[i]) ++j;
    const double t = static_cast<double>(j - i);
    t3 += t * t * t - t;
    i = j;
  }
  return t3;
}

// counts[s]: the subsets of `scores` of exactly `k` elements whose scores sum to s.
std::vector<double> subset_sums_of_size(const std::vector<long>& scores, size_t k) {
  const long total = std::accumulate(scores.begin(), scores.end(), 0L);
  std::vector<std::vector<double>> c(k + 1, std::vector<double>(static_cast<size_t>(total) + 1, 0.0));
  c[0][0] = 1.0;
  size_t seen = 0;
  for (long s : scores) {
    ++seen;
    for (size_t j = std::min(k, seen); j >= 1; --j)
      for (long x = total; x >= s; --x) c[j][static_cast<size_t>(x)] += c[j - 1][static_cast<size_t>(x - s)];
  }
  return c[k];
}

// counts[s]: the subsets of `scores` (any size) whose scores sum to s.
std::vector<double> subset_sums(const std::vector<long>& scores) {
  const long total = std::accumulate(scores.begin(), scores.end(), 0L);
  std::vector<double> c(static_cast<size_t>(total) + 1, 0.0);
  c[0] = 1.0;
  for (long s : scores)
    for (long x = total; x >= s; --x) c[static_cast<size_t>(x)] += c[static_cast<size_t>(x - s)];
  return c;
}

// Two-sided p of an exact permutation distribution: the mass at least as far from the mean as `observed`.
double two_sided(const std::vector<double>& counts, double observed) {
  double total = 0, mean = 0;
  for (size_t s = 0; s < counts.size(); ++s) total += counts[s], mean += counts[s] * static_cast<double>(s);
  mean /= total;
  const double distance = std::abs(observed - mean) - 1e-9;
  double tail = 0;
  for (size_t s = 0; s < counts.size(); ++s)
    if (std::abs(static_cast<double>(s) - mean) >= distance) tail += counts[s];
  return std::min(1.0, tail / total);
}

// The largest c with P(X <= c - 1) <= alpha / 2 under `counts` (a null distribution over 0..max), the
// rank of the interval's lower end among the sorted estimates (0: unbounded).
size_t interval_rank(const std::vector<double>& counts, double confidence) {
  double total = 0;
  for (double c : counts) total += c;
  const double half = (1.0 - confidence) / 2.0 * total * (1 + 1e-12);
  double below = 0;
  size_t c = 0;
  while (c < counts.size() && below + counts[c] <= half) below += counts[c], ++c;
  return c;  // P(X <= c - 1) <= alpha / 2 < P(X <= c)
}

ShiftEstimate from_sorted(const std::vector<double>& sorted, size_t c) {
  ShiftEstimate s;
  const size_t m = sorted.size();
  s.estimate = m % 2 ? sorted[m / 2] : 0.5 * (sorted[m / 2 - 1] + sorted[m / 2]);
  s.lo = c >= 1 && c <= m ? sorted[c - 1] : -kInf;
  s.hi = c >= 1 && c <= m ? sorted[m - c] : kInf;
  return s;
}
}  // namespace

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

double normal_quantile(double p) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("normal_quantile: p outside (0, 1)");
  double lo = -40.0, hi = 40.0;  // bisection on the CDF: exact to 1e-12, and called rarely
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (normal_cdf(mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

RankTest mann_whitney(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || b.empty()) throw std::invalid_argument("Mann-Whitney: empty sample");
  require_finite(a, "Mann-Whitney"), require_finite(b, "Mann-Whitney");
  std::vector<double> pooled(a);
  pooled.insert(pooled.end(), b.begin(), b.end());
  const std::vector<long> r = doubled_midranks(pooled);
  const size_t n1 = a.size(), n2 = b.size(), n = n1 + n2;
  const long r1 = std::accumulate(r.begin(), r.begin() + static_cast<long>(n1), 0L);
  RankTest t;
  t.n = n;
  t.statistic = static_cast<double>(r1) / 2.0 - static_cast<double>(n1) * (n1 + 1) / 2.0;
  if (n <= kExactLimit) {
    t.p_two_sided = two_sided(subset_sums_of_size(r, n1), static_cast<double>(r1));
    t.exact = true;
    return t;
  }
  const double nn = static_cast<double>(n1) * n2, mean = nn / 2.0;
  const double var = nn / 12.0 * ((n + 1.0) - tie_term(pooled) / (static_cast<double>(n) * (n - 1.0)));
  if (var <= 0) return t;  // every value equal
  const double z = std::max(0.0, std::abs(t.statistic - mean) - 0.5) / std::sqrt(var);
  t.p_two_sided = std::min(1.0, 2.0 * (1.0 - normal_cdf(z)));
  return t;
}

RankTest wilcoxon_signed_rank(const std::vector<double>& d) {
  require_finite(d, "signed-rank test");
  std::vector<double> magnitudes;
  std::vector<bool> positive;
  for (double x : d)
    if (x != 0.0) magnitudes.push_back(std::abs(x)), positive.push_back(x > 0);
  RankTest t;
  t.n = magnitudes.size();
  if (t.n == 0) return t;
  const std::vector<long> r = doubled_midranks(magnitudes);
  long w2 = 0;
  for (size_t i = 0; i < r.size(); ++i) w2 += positive[i] ? r[i] : 0;
  t.statistic = static_cast<double>(w2) / 2.0;
  if (t.n <= kExactLimit) {
    t.p_two_sided = two_sided(subset_sums(r), static_cast<double>(w2));
    t.exact = true;
    return t;
  }
  const double n = static_cast<double>(t.n);
  const double mean = n * (n + 1) / 4.0, var = n * (n + 1) * (2 * n + 1) / 24.0 - tie_term(magnitudes) / 48.0;
  if (var <= 0) return t;
  const double z = std::max(0.0, std::abs(t.statistic - mean) - 0.5) / std::sqrt(var);
  t.p_two_sided = std::min(1.0, 2.0 * (1.0 - normal_cdf(z)));
  return t;
}

double smallest_p_paired(size_t pairs) { return pairs == 0 ? 1.0 : std::min(1.0, std::ldexp(1.0, 1 - static_cast<int>(pairs))); }

double smallest_p_unpaired(size_t n1, size_t n2) {
  if (n1 == 0 || n2 == 0) return 1.0;
  double log_choose =
      std::lgamma(static_cast<double>(n1 + n2) + 1) - std::lgamma(static_cast<double>(n1) + 1) - std::lgamma(static_cast<double>(n2) + 1);
  return std::min(1.0, 2.0 * std::exp(-log_choose));
}

ShiftEstimate hodges_lehmann(const std::vector<double>& a, const std::vector<double>& b, double confidence) {
  if (a.empty() || b.empty()) throw std::invalid_argument("Hodges-Lehmann: empty sample");
  require_finite(a, "Hodges-Lehmann"), require_finite(b, "Hodges-Lehmann");
  std::vector<double> d;
  d.reserve(a.size() * b.size());
  for (double x : a)
    for (double y : b) d.push_back(y - x);
  std::sort(d.begin(), d.end());
  const size_t m = a.size(), n = b.size();
  size_t c;
  if (m + n <= kExactLimit) {
    std::vector<long> ranks(m + n);
    std::iota(ranks.begin(), ranks.end(), 1L);
    const std::vector<double> r1 = subset_sums_of_size(ranks, m);  // index: the first sample's rank sum
    const size_t offset = m * (m + 1) / 2;                         // U = R1 - m(m+1)/2
    c = interval_rank(std::vector<double>(r1.begin() + static_cast<long>(offset), r1.end()), confidence);
  } else {
    const double mn = static_cast<double>(m) * n, z = normal_quantile(0.5 + confidence / 2.0);
    c = static_cast<size_t>(std::max(0.0, std::floor(mn / 2.0 - z * std::sqrt(mn * (m + n + 1.0) / 12.0) + 0.5)));
  }
  return from_sorted(d, c);
}

ShiftEstimate hodges_lehmann_paired(const std::vector<double>& diff, double confidence) {
  if (diff.empty()) throw std::invalid_argument("Hodges-Lehmann: no differences");
  require_finite(diff, "Hodges-Lehmann");
  const size_t n = diff.size();
  std::vector<double> walsh;
  walsh.reserve(n * (n + 1) / 2);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i; j < n; ++j) walsh.push_back(0.5 * (diff[i] + diff[j]));
  std::sort(walsh.begin(), walsh.end());
  size_t c;
  if (n <= kExactLimit) {
    std::vector<long> ranks(n);
    std::iota(ranks.begin(), ranks.end(), 1L);
    c = interval_rank(subset_sums(ranks), confidence);
  } else {
    const double m = static_cast<double>(walsh.size()), z = normal_quantile(0.5 + confidence / 2.0);
    const double nn = static_cast<double>(n);
    c = static_cast<size_t>(std::max(0.0, std::floor(m / 2.0 - z * std::sqrt(nn * (nn + 1) * (2 * nn + 1) / 24.0) + 0.5)));
  }
  return from_sorted(walsh, c);
}

std::vector<bool> holm(const std::vector<double>& p, double alpha, std::vector<double>* levels) {
  std::vector<size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t i, size_t j) { return p[i] < p[j]; });
  std::vector<bool> reject(p.size(), false);
  if (levels) levels->assign(p.size(), 0.0);
  bool still = true;
  for (size_t k = 0; k < order.size(); ++k) {
    const double level = alpha / static_cast<double>(order.size() - k);
    if (levels) (*levels)[order[k]] = level;
    still = still && p[order[k]] <= level;
    reject[order[k]] = still;
  }
  return reject;
}

}  // namespace shadebench
