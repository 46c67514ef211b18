#pragma once
// An approximation's frame time against its exact sibling's in the same run (docs/design.md,
// Approximations): the gate's independent samples (one median per case and process, samples.h), paired
// by process as `ab` pairs them, since each process measured both cases interleaved.
#include <cmath>
#include <set>
#include <vector>

#include "harness/app/compare/samples.h"

namespace shadebench {

struct SiblingTiming {
  double ratio = NAN;         // approximation / sibling: exp of the Hodges-Lehmann estimate of the log ratios
  double lo = NAN, hi = NAN;  // its 95% interval; NaN where the processes are too few for one
  size_t processes = 0;       // the processes that measured both
};
// Every approximation's timing against its sibling (CaseResult::sibling_case), on the gate's clock for
// this run (choose_clock), over its finished processes: what the runner and merge store in results.csv.
void fill_sibling_timings(RunFolder& run);

SiblingTiming sibling_timing(const std::vector<FrameRecord>& approximation, const std::vector<FrameRecord>& sibling, SampleClock clock,
                             const std::set<uint32_t>& finished);

}  // namespace shadebench
