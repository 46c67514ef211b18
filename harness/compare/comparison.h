#pragma once
// `compare`'s judgement: per matched case, the calibrated median ratio new/baseline with a 95%
// interval, a Mann-Whitney U p-value, a verdict, and the quality gate.
//
// Samples: per-round medians. Frames within a round are serially correlated (caches, clocks, the other
// tenant of the machine), so they are not independent samples; the per-round medians of interleaved
// rounds are much closer to independent. On a software renderer timed by the wall clock they are
// medians of the process's CPU time per frame (`cpu_ms`): that is the work the frame cost, which a
// neighbour taking one of the cores does not stretch (measured here: the same case 15.9 ms wall quiet,
// 22.2 ms with one core busy, its CPU time unchanged). Elsewhere they are the frame times of the
// run's clock.
//
// Machine state: only the rounds that ran in a common machine state are compared (machine_state.h),
// and their ratio is divided by the calibration's ratio over the same rounds. The Mann-Whitney test
// runs on the raw samples, and a regression needs the raw and the calibrated ratio past the threshold.
// Measured on this machine (scripts/bench_compare.sh) before this design: one calibration ratio for
// the whole run flagged A/A pairs whenever the machine changed speed state between the runs, since the
// cases respond to a state change by 5% to 50%; dividing each round by its own calibration let a 20%
// slowdown through.
#include <string>
#include <vector>

#include "harness/compare/machine_state.h"
#include "harness/compare/run_data.h"

namespace shadebench {

enum class SampleChoice { Auto, Frame, Cpu };

struct CompareOptions {
  double threshold = 0.05;  // relative slowdown (or speed-up) that matters
  double alpha = 0.01;
  bool calibrate = true;    // match machine states and divide by the calibration ratio
  SampleChoice samples = SampleChoice::Auto;  // cpu_ms on a software renderer timed by the wall clock
  double state_tolerance = 0.08;  // rounds whose calibration lies within this of a common level match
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
  size_t n_base = 0, n_new = 0;            // samples compared: rounds in the common machine state
  size_t rounds_base = 0, rounds_new = 0;  // rounds measured
  double frame_ratio = 0;    // the same ratio on the frame times (`ms`), for reference
  double calibration_ratio = 1;  // the calibration's ratio over the compared rounds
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
  std::string note;  // why a verdict is unreliable; a changed draw path
};

struct Comparison {
  std::vector<CaseComparison> cases;
  std::vector<std::string> only_in_baseline, only_in_new;
  double calibration_ratio = 1;  // median new / baseline of the calibration row (raw, whole runs)
  SampleClock clock = SampleClock::Frame;  // which time the samples are
  double geomean_ratio = 1;      // over the matched cases
  size_t regressions = 0, improvements = 0, quality_regressions = 0, unreliable = 0;
  bool any_regression() const { return regressions > 0 || quality_regressions > 0; }
};

// Per-round medians of a case's frame times, in round order.
std::vector<double> round_medians(const std::vector<FrameSample>& frames);

// What SampleChoice::Auto resolves to for two runs; throws InputError when cpu is asked for and a
// run lacks cpu_ms.
SampleClock resolve_samples(const RunData& baseline, const RunData& fresh, SampleChoice choice);

// Throws InputError when a run lacks what the comparison needs (e.g. a calibration row when calibrating).
Comparison compare_runs(const RunData& baseline, const RunData& fresh, const CompareOptions& options);

}  // namespace shadebench
