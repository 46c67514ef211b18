#include "harness/compare/machine_state.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "harness/timing/stats.h"

namespace shadebench {

double sample_of(const FrameSample& f, SampleClock clock) { return clock == SampleClock::Cpu ? f.cpu_ms : f.ms; }

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double median(std::vector<double> v) { return v.empty() ? kNaN : summarize(std::move(v)).median; }
}  // namespace

std::vector<RoundSample> round_samples(const std::vector<FrameSample>& frames, const std::vector<FrameSample>& calibration,
                                       SampleClock clock, const std::vector<CalibrationPart>& parts) {
  using ByRound = std::map<uint32_t, std::vector<double>>;
  auto by_round_of = [clock](const std::vector<FrameSample>& fs) {
    ByRound m;
    for (const auto& f : fs) m[f.round].push_back(sample_of(f, clock));
    return m;
  };
  ByRound by_round = by_round_of(frames), calibration_by_round = by_round_of(calibration);
  std::vector<std::pair<ByRound, double>> weighted;  // the parts with a weight
  double light_weight = 1.0;
  for (const auto& p : parts)
    if (p.frames && p.weight != 0.0) weighted.emplace_back(by_round_of(*p.frames), p.weight), light_weight -= p.weight;
  auto round_median = [](const ByRound& m, uint32_t round) {
    auto it = m.find(round);
    return it == m.end() ? kNaN : median(it->second);
  };
  std::vector<RoundSample> out;
  for (auto& [round, values] : by_round) {
    RoundSample s;
    s.round = round;
    s.value = median(std::move(values));
    s.state = round_median(calibration_by_round, round);
    // The light calibration's weight is 1 less the others', negative for a fitted exponent above 1.
    double log_divisor = std::fabs(light_weight) > 1e-12 ? light_weight * std::log(s.state) : 0.0;
    for (const auto& [m, w] : weighted) log_divisor += w * std::log(round_median(m, round));
    s.divisor = std::exp(log_divisor);
    out.push_back(s);
  }
  return out;
}

double calibration_weight(double triangles, double calibration_triangles, double dense_triangles) {
  if (!(triangles > 0) || !(calibration_triangles > 0) || !(dense_triangles > calibration_triangles)) return 0.0;
  const double w = std::log(triangles / calibration_triangles) / std::log(dense_triangles / calibration_triangles);
  return std::clamp(w, 0.0, 1.0);
}

StateMatch match_states(const std::vector<RoundSample>& base, const std::vector<RoundSample>& fresh, double tolerance) {
  StateMatch m;
  m.keep_base.assign(base.size(), false);
  m.keep_new.assign(fresh.size(), false);
  if (std::isinf(tolerance)) {
    m.keep_base.assign(base.size(), true);
    m.keep_new.assign(fresh.size(), true);
    m.kept_base = base.size();
    m.kept_new = fresh.size();
    m.level = kNaN;
    return m;
  }
  const double width = std::log1p(tolerance);
  auto near = [&](double state, double level) { return std::isfinite(state) && std::fabs(std::log(state / level)) <= width; };
  auto count = [&](const std::vector<RoundSample>& rs, double level) {
    size_t n = 0;
    for (const auto& r : rs) n += near(r.state, level);
    return n;
  };
  m.level = kNaN;
  size_t best_min = 0, best_sum = 0;
  for (const auto* side : {&base, &fresh})
    for (const auto& candidate : *side) {
      const double level = candidate.state;
      if (!std::isfinite(level) || level <= 0) continue;
      const size_t b = count(base, level), n = count(fresh, level);
      const size_t lo = std::min(b, n), sum = b + n;
      if (lo > best_min || (lo == best_min && sum > best_sum) ||
          (lo == best_min && sum == best_sum && std::isfinite(m.level) && level < m.level)) {
        best_min = lo;
        best_sum = sum;
        m.level = level;
      }
    }
  if (!std::isfinite(m.level)) return m;
  for (size_t i = 0; i < base.size(); ++i) m.kept_base += (m.keep_base[i] = near(base[i].state, m.level));
  for (size_t i = 0; i < fresh.size(); ++i) m.kept_new += (m.keep_new[i] = near(fresh[i].state, m.level));
  return m;
}

StateMatch nearest_states(const std::vector<RoundSample>& base, const std::vector<RoundSample>& fresh, double tolerance,
                          size_t min_rounds) {
  const double width = std::log1p(tolerance);
  auto near = [&](double state, double level) { return std::isfinite(state) && std::fabs(std::log(state / level)) <= width; };
  // A run's levels with enough rounds near them (each round's own state is a candidate).
  auto dense_levels = [&](const std::vector<RoundSample>& rs) {
    std::vector<double> levels;
    for (const auto& c : rs) {
      if (!std::isfinite(c.state) || c.state <= 0) continue;
      size_t n = 0;
      for (const auto& r : rs) n += near(r.state, c.state);
      if (n >= min_rounds) levels.push_back(c.state);
    }
    return levels;
  };
  StateMatch m;
  m.level = kNaN;
  m.keep_base.assign(base.size(), false);
  m.keep_new.assign(fresh.size(), false);
  const std::vector<double> lb = dense_levels(base), ln = dense_levels(fresh);
  if (lb.empty() || ln.empty()) {  // a run that held no state: nothing to compare across states; the
    // other run keeps its first level's rounds, so that kept_base or kept_new says which run it was
    for (size_t i = 0; i < base.size() && !lb.empty(); ++i) m.kept_base += (m.keep_base[i] = near(base[i].state, lb[0]));
    for (size_t i = 0; i < fresh.size() && !ln.empty(); ++i) m.kept_new += (m.keep_new[i] = near(fresh[i].state, ln[0]));
    return m;
  }
  double best_b = kNaN, best_n = kNaN, best_gap = std::numeric_limits<double>::infinity();
  for (double b : lb)
    for (double n : ln) {
      const double gap = std::fabs(std::log(n / b));
      if (gap < best_gap) best_gap = gap, best_b = b, best_n = n;
    }
  for (size_t i = 0; i < base.size(); ++i) m.kept_base += (m.keep_base[i] = near(base[i].state, best_b));
  for (size_t i = 0; i < fresh.size(); ++i) m.kept_new += (m.keep_new[i] = near(fresh[i].state, best_n));
  return m;
}

}  // namespace shadebench
