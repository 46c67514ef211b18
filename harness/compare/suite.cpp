#include "harness/compare/suite.h"

#include <cmath>
#include <cstdio>
#include <numeric>

#include "harness/compare/rank_tests.h"
#include "harness/timing/stats.h"

namespace shadebench {
namespace {
double median_of(std::vector<double> v) { return v.empty() ? NAN : summarize(std::move(v)).median; }
}  // namespace

// The suite's numbers over every case with suite ratios on its first gating clock (a case whose runs
// never held a state for kSuiteMinRounds rounds is left out: its ratios would come from mixed rounds).
// Returns whether the suite takes part in the tests.
bool prepare_suite(Comparison& cmp, const CompareOptions& o) {
  SuiteTest& s = cmp.suite;
  std::vector<double> logs, raw_logs, calibrations;
  for (const auto& c : cmp.cases)
    for (const auto& t : c.tests) {
      if (!t.gates) continue;
      if (t.suite_ratio > 0 && std::isfinite(t.suite_ratio) && t.suite_raw_ratio > 0 && std::isfinite(t.suite_raw_ratio)) {
        logs.push_back(std::log(t.suite_ratio));
        raw_logs.push_back(std::log(t.suite_raw_ratio));
        calibrations.push_back(t.suite_calibration_ratio);
      }
      break;  // the first gating clock speaks for the case
    }
  s.cases = logs.size();
  if (s.cases == 0) {
    s.note = "no case was tested";
    return false;
  }
  auto mean = [](const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()); };
  s.ratio = std::exp(mean(logs));
  s.raw_ratio = std::exp(mean(raw_logs));
  s.calibration_ratio = median_of(calibrations);
  if (o.min_suite_cases == 0 || s.cases < o.min_suite_cases) {
    char buf[96];
    if (o.min_suite_cases == 0) std::snprintf(buf, sizeof buf, "suite gate off");
    else std::snprintf(buf, sizeof buf, "%zu tested cases, fewer than %zu", s.cases, o.min_suite_cases);
    s.note = buf;
    return false;
  }
  const SignedRank w = wilcoxon_signed_rank(logs);
  s.p_value = w.p_two_sided;
  s.exact_p = w.exact;
  return true;
}

// Past the threshold and significant. The raw ratio's veto (a change that only the calibration shows)
// applies where the runs ran in one state (their calibration ratio within the state tolerance); across
// states the raw ratio carries the state change itself, and the calibration's tracking of the suite is
// what was measured (SuiteTest).
void judge_suite(SuiteTest& s, const CompareOptions& o) {
  const bool one_state = std::fabs(std::log(s.calibration_ratio)) <= std::log1p(o.state_tolerance);
  const bool slower = s.ratio > 1.0 + o.threshold, faster = s.ratio < 1.0 - o.threshold;
  const bool vetoed = one_state && ((slower && s.raw_ratio <= 1.0 + o.threshold) || (faster && s.raw_ratio >= 1.0 - o.threshold));
  s.verdict = Verdict::Unchanged;
  if (s.significant && !vetoed) s.verdict = slower ? Verdict::Regression : faster ? Verdict::Improvement : Verdict::Unchanged;
  if (s.significant && vetoed) s.note = "the raw ratio does not pass the threshold: only the calibration changed";
}

}  // namespace shadebench
