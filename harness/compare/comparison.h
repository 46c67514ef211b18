#pragma once
// `compare`'s judgement: per matched case, the calibrated median ratio new/baseline with a 95%
// interval, a Mann-Whitney U p-value, a verdict, and the quality gate.
//
// Samples: per-round medians. Frames within a round are serially correlated (caches, clocks, the other
// tenant of the machine), so they are not independent samples; the per-round medians of interleaved
// rounds are much closer to independent. The Mann-Whitney test runs on the raw samples. The ratio is
// reported raw and calibrated (divided by the calibration ratio new/baseline), and a regression needs
// both past the threshold: the calibration vetoes a slowdown the whole machine shows, the raw ratio one
// that only the calibration shows. Measured on this machine (scripts/bench_compare.sh): dividing every
// round by its own calibration median let a 20% slowdown through, and trusting the calibrated ratio
// alone flagged A/A pairs whenever the calibration workload drifted differently from the cases.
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
  double raw_ratio = 0;      // new / baseline: exp(Hodges-Lehmann shift of the log per-round medians)
  double ratio = 0;          // raw_ratio / calibration ratio (= raw_ratio with --no-calibration)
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
