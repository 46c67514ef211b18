#pragma once
// `compare`'s judgement: per matched case, the calibrated median ratio new/baseline with a 95%
// interval, a Mann-Whitney U p-value, a verdict, and the quality gate.
//
// Samples: per-round medians. Frames within a round are serially correlated (caches, clocks, the other
// tenant of the machine), so they are not independent samples; the per-round medians of interleaved
// rounds are much closer to independent. The new run's samples are divided by the calibration ratio
// (median calibration frame new / baseline), which cancels the machine's drift between the two runs
// (--no-calibration: raw). Dividing each round by its own calibration was tried and rejected: measured
// seconds apart from the case, a round's calibration added more noise than it removed (on this
// machine a 20% slowdown then went unflagged; with the run-level ratio it is flagged at 5 to 8%).
#include <string>
#include <vector>

#include "harness/compare/run_data.h"

namespace shadebench {

struct CompareOptions {
  double threshold = 0.05;  // relative slowdown (or speed-up) that matters
  double alpha = 0.01;
  bool calibrate = true;
  size_t min_samples = 9;   // fewer per side: the verdict is unreliable
  double quality_tolerance = 0.01;  // relative growth of interior RMSE that is a quality regression
  // Holm's step-down correction over the matched cases keeps the chance of any false alarm in a whole
  // comparison at alpha (24 cases tested each at 0.01 would raise one in about a fifth of A/A pairs).
  bool family_wise = true;
};

enum class Verdict { Unchanged, Regression, Improvement, Unreliable };
std::string to_string(Verdict v);

struct CaseComparison {
  std::string case_id, key;
  size_t n_base = 0, n_new = 0;
  double raw_ratio = 0;      // median new / median baseline of the raw frame times
  double ratio = 0;          // calibrated (or raw with --no-calibration): exp(Hodges-Lehmann of log samples)
  double ratio_lo = 0, ratio_hi = 0;  // its 95% interval
  double p_value = 1;
  bool exact_p = false;
  double alpha_used = 0;     // the per-case level after Holm's correction
  bool significant = false;
  Verdict verdict = Verdict::Unchanged;
  bool quality_regression = false;
  std::string quality_note;
};

struct Comparison {
  std::vector<CaseComparison> cases;
  std::vector<std::string> only_in_baseline, only_in_new;
  double calibration_ratio = 1;  // median new / baseline of the calibration row (raw)
  double geomean_ratio = 1;      // over the matched cases
  size_t regressions = 0, improvements = 0, quality_regressions = 0, unreliable = 0;
  bool any_regression() const { return regressions > 0 || quality_regressions > 0; }
};

// Per-round medians of a case's frames, in round order.
std::vector<double> round_medians(const std::vector<FrameSample>& frames);

// Throws InputError when a run lacks what the comparison needs (e.g. a calibration row when calibrating).
Comparison compare_runs(const RunData& baseline, const RunData& fresh, const CompareOptions& options);

}  // namespace shadebench
