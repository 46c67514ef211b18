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

}  // namespace shadebench
