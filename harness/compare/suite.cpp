#include "harness/compare/suite.h"

#include <cmath>
#include <cstdio>
#include <map>

#include "harness/compare/rank_tests.h"
#include "harness/timing/stats.h"

namespace shadebench {
namespace {
struct SuiteRound {
  double log_sum = 0;  // of log(value / the case's baseline median)
  double log_divisor_sum = 0;  // of log(the case's divisor)
  size_t cases = 0;
  bool divisors = true;  // every case's divisor known
};

// The suite's per-round values of one run: rounds in which every case was measured (and, calibrating,
// the calibration too); `calibrated` divides each by the geometric mean of the cases' divisors in the
// round (the round's calibration, or with the ladder each case's blend of both calibrations).
void suite_rounds(const std::vector<std::vector<RoundSample>>& cases, const std::vector<double>& reference, bool calibrate,
                  std::vector<double>& raw, std::vector<double>& calibrated, std::vector<double>& states) {
  std::map<uint32_t, SuiteRound> rounds;
  for (size_t i = 0; i < cases.size(); ++i)
    for (const auto& r : cases[i]) {
      if (!(r.value > 0) || !std::isfinite(r.value)) continue;
      SuiteRound& s = rounds[r.round];
      s.log_sum += std::log(r.value / reference[i]);
      ++s.cases;
      if (r.divisor > 0 && std::isfinite(r.divisor)) s.log_divisor_sum += std::log(r.divisor);
      else s.divisors = false;
    }
  for (const auto& [round, s] : rounds) {
    if (s.cases != cases.size()) continue;
    if (calibrate && !s.divisors) continue;
    const double n = static_cast<double>(s.cases);
    const double value = std::exp(s.log_sum / n), divisor = calibrate ? std::exp(s.log_divisor_sum / n) : 1.0;
    raw.push_back(value);
    calibrated.push_back(value / divisor);
    states.push_back(divisor);
  }
}
}  // namespace

bool prepare_suite(SuiteTest& s, const SuiteInput& in, const CompareOptions& o) {
  s.cases = in.base.size();
  char buf[128];
  if (o.min_suite_cases == 0) {
    s.note = "suite gate off";
    return false;
  }
  if (s.cases < o.min_suite_cases) {
    std::snprintf(buf, sizeof buf, "%zu cases, fewer than %zu", s.cases, o.min_suite_cases);
    s.note = buf;
    return false;
  }
  // Each case relative to its baseline median, so that every case weighs the same in the mean.
  std::vector<double> reference;
  for (const auto& rounds : in.base) {
    std::vector<double> v;
    for (const auto& r : rounds)
      if (r.value > 0 && std::isfinite(r.value)) v.push_back(r.value);
    if (v.empty()) {
      s.note = "a case has no frames in the baseline";
      return false;
    }
    reference.push_back(summarize(std::move(v)).median);
  }
  std::vector<double> rb, cb, sb, rn, cn, sn;
  suite_rounds(in.base, reference, o.calibrate, rb, cb, sb);
  suite_rounds(in.fresh, reference, o.calibrate, rn, cn, sn);
  s.rounds_base = cb.size();
  s.rounds_new = cn.size();
  if (s.rounds_base < o.min_samples || s.rounds_new < o.min_samples) {
    std::snprintf(buf, sizeof buf, "only %zu and %zu rounds measured every case, fewer than %zu", s.rounds_base, s.rounds_new,
                  o.min_samples);
    s.note = buf;
    return false;
  }
  const ShiftEstimate hl = hodges_lehmann_log(cb, cn);
  s.ratio = std::exp(hl.estimate);
  s.ratio_lo = std::exp(hl.lo);
  s.ratio_hi = std::exp(hl.hi);
  s.raw_ratio = std::exp(hodges_lehmann_log(rb, rn).estimate);
  s.calibration_ratio = std::exp(hodges_lehmann_log(sb, sn).estimate);
  const MannWhitney mw = mann_whitney(cb, cn);
  s.p_value = mw.p_two_sided;
  s.exact_p = mw.exact;
  return true;
}

// Past the threshold and significant. The raw ratio's veto (a change that only the calibration shows)
// applies where the runs ran in one state (their calibration ratio within the state tolerance); across
// states the raw ratio carries the state change itself, and the calibration's tracking of the suite is
// what was measured (SuiteTest).
void judge_suite(SuiteTest& s, const CompareOptions& o) {
  const bool one_state = !o.calibrate || std::fabs(std::log(s.calibration_ratio)) <= std::log1p(o.state_tolerance);
  const bool slower = s.ratio > 1.0 + o.threshold, faster = s.ratio < 1.0 - o.threshold;
  const bool vetoed = one_state && ((slower && s.raw_ratio <= 1.0 + o.threshold) || (faster && s.raw_ratio >= 1.0 - o.threshold));
  s.verdict = Verdict::Unchanged;
  if (s.significant && !vetoed) s.verdict = slower ? Verdict::Regression : faster ? Verdict::Improvement : Verdict::Unchanged;
  if (s.significant && vetoed) s.note = "the raw ratio does not pass the threshold: only the calibration changed";
}

}  // namespace shadebench
