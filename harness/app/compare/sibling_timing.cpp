#include "harness/app/compare/sibling_timing.h"

#include "harness/core/rank_tests.h"

namespace shadebench {

SiblingTiming sibling_timing(const std::vector<FrameRecord>& approximation, const std::vector<FrameRecord>& sibling, SampleClock clock,
                             const std::set<uint32_t>& finished) {
  const std::map<uint32_t, double> a = process_medians(approximation, clock, finished), s = process_medians(sibling, clock, finished);
  std::vector<double> log_ratios;
  for (const auto& [process, median] : a)
    if (auto it = s.find(process); it != s.end()) log_ratios.push_back(std::log(median / it->second));
  SiblingTiming t;
  t.processes = log_ratios.size();
  if (log_ratios.empty()) return t;
  const ShiftEstimate e = hodges_lehmann_paired(log_ratios);
  t.ratio = std::exp(e.estimate);
  if (std::isfinite(e.lo) && std::isfinite(e.hi)) t.lo = std::exp(e.lo), t.hi = std::exp(e.hi);
  return t;
}

void fill_sibling_timings(RunFolder& run) {
  const SampleClock clock = choose_clock(run, run, SampleChoice::Auto);
  const std::set<uint32_t> finished = run.finished_processes();
  for (CaseResult& r : run.cases) {
    r.sibling_time_ratio = r.sibling_time_ratio_lo = r.sibling_time_ratio_hi = std::nullopt;
    r.sibling_time_processes = std::nullopt;
    auto own = run.frames.find(r.id), sibling = run.frames.find(r.sibling_case);
    if (r.sibling_case.empty() || own == run.frames.end() || sibling == run.frames.end()) continue;
    const SiblingTiming t = sibling_timing(own->second, sibling->second, clock, finished);
    if (t.processes == 0) continue;
    r.sibling_time_processes = t.processes;
    if (std::isfinite(t.ratio)) r.sibling_time_ratio = t.ratio;
    if (std::isfinite(t.lo) && std::isfinite(t.hi)) r.sibling_time_ratio_lo = t.lo, r.sibling_time_ratio_hi = t.hi;
  }
}

}  // namespace shadebench
