#pragma once
// `compare`'s judgement: per matched case, the calibrated median ratio new/baseline with a 95%
// interval, a Mann-Whitney U p-value, a verdict, and the quality gate.
//
// Samples: per-round medians. Frames within a round are serially correlated (caches, clocks, the other
// tenant of the machine), so they are not independent samples; the per-round medians of interleaved
// rounds are much closer to independent. They are medians of the frame times (`ms`, the run's clock),
// except on a software renderer timed by the wall clock, where the process's CPU time per frame
// (`cpu_ms`) gates and the frame times are shown: the CPU time is the work the frame cost, which a
// neighbour taking one of the cores does not stretch (measured here, pixel 1e5 triangles 8 lights:
// median 14.7 ms wall on a quiet machine, 22.4 ms with a busy loop on the other core; CPU time 25.2
// and 24.9 ms). SampleChoice::Both gates on either clock, with Holm's correction over every test.
//
// Machine state: only the rounds that ran in a common machine state are compared (machine_state.h),
// and their ratio is divided by the calibration's ratio over the same rounds. The Mann-Whitney test
// runs on the raw samples, and a regression needs the raw and the calibrated ratio past the threshold.
// Measured on this machine (scripts/bench_compare.sh) before this design: one calibration ratio for
// the whole run flagged A/A pairs whenever the machine changed speed state between the runs, since the
// cases respond to a state change by 5% to 50%; dividing each round by its own calibration let a 20%
// slowdown through.
#include <cmath>
#include <string>
#include <vector>

#include "harness/compare/machine_state.h"
#include "harness/compare/response.h"
#include "harness/compare/run_data.h"

namespace shadebench {

// auto: the frame times, except on a software renderer timed by the wall clock, where the CPU time
// gates and the frame times are shown beside; both: either clock's regression gates.
enum class SampleChoice { Auto, Frame, Cpu, Both };

struct TestedClock {
  SampleClock clock = SampleClock::Frame;
  bool gates = true;  // its verdicts count; otherwise its numbers are shown for reference
};
bool operator==(const TestedClock& a, const TestedClock& b);

struct CompareOptions {
  double threshold = 0.05;  // relative slowdown (or speed-up) that matters
  double alpha = 0.01;
  bool calibrate = true;    // match machine states and divide by the calibration ratio
  bool dense_calibration = true;  // divide each case by the ladder of both calibrations (calibration.h)
  bool texture_calibration = true;  // textured cases: calibration-texture as the ladder's low rung
  const ResponseModel* response = nullptr;  // fitted exponents on the dense calibration (response.h), by case
  SampleChoice samples = SampleChoice::Auto;
  // Rounds whose calibration lies within this of a common level match. Below the threshold on purpose:
  // inside the window the cases can still respond 2-3x as much as the calibration (measured with
  // scripts/bench_compare.sh on three sets of ten A/A pairs: 8% let 2 pairs of one set through, 4% none
  // of the 30, while judging 18 of them).
  double state_tolerance = 0.04;
  size_t min_samples = 9;   // fewer rounds a side in a common state: the verdict is unreliable
  // Across machine states (too few rounds in a common one, but enough on each side), each run's rounds
  // around its state nearest the other's are compared and the calibrated ratio must also clear the
  // calibration ratio c (or 1/c) to this power. A state change moved the 24 ci cases by c^0.24 to
  // c^1.44 between the 2.6 and 3.5 ms states (68 against 229 rounds), and the two cheapest cases by
  // c^1.9 in one pooled comparison between the 4.2 and 5.1 ms states, which a power of 0.5 flagged: an
  // unchanged case's calibrated ratio can reach c^0.9, so only a change beyond c stands out (the raw
  // ratio's veto covers the other direction). Negative: no verdict across states.
  double cross_state_exponent = 1.0;
  // The suite gate (SuiteTest) needs this many cases: its tracking of the calibration was measured with
  // 24, whose different responses to a change of state average out; a few cases do not. 0: no gate.
  size_t min_suite_cases = 8;
  double quality_tolerance = 0.01;  // relative growth of interior RMSE that is a quality regression
  // Holm's step-down correction over all tests keeps the chance of any false alarm in a whole
  // comparison at alpha (24 cases tested each at 0.01 would raise one in about a fifth of A/A pairs).
  bool family_wise = true;
};

enum class Verdict { Unchanged, Regression, Improvement, Unreliable };
std::string to_string(Verdict v);
const char* column_of(SampleClock clock);  // "ms" or "cpu_ms"

// One case on one clock.
struct ClockTest {
  SampleClock clock = SampleClock::Frame;
  bool gates = true;
  size_t n_base = 0, n_new = 0;            // samples compared: rounds in the common machine state
  size_t rounds_base = 0, rounds_new = 0;  // rounds measured
  bool judged = false;       // enough rounds a side in a common state to test at all
  bool across_states = false;  // not judged, but tested over every round with the cross-state margin
  double cutoff = 0;         // the ratio a regression must exceed (1 + threshold, more across states)
  double calibration_ratio = 1;  // the calibration's ratio over the compared rounds (this clock)
  double raw_ratio = 0;      // new / baseline: exp(Hodges-Lehmann shift of the log per-round medians)
  double ratio = 0;          // raw_ratio / calibration ratio (= raw_ratio with --no-calibration)
  double ratio_lo = 0, ratio_hi = 0;  // its 95% interval
  double p_value = 1;
  bool exact_p = false;
  double alpha_used = 0;     // the level after Holm's correction
  bool significant = false;
  Verdict verdict = Verdict::Unchanged;
  std::string note;          // why it is unreliable
};

// A matched case: its tests, and as a ClockTest the deciding one (the regression or improvement,
// else the frame-time test) with the case's own verdict.
struct CaseComparison : ClockTest {
  std::string case_id, key;
  std::vector<ClockTest> tests;  // in the order of Comparison::clocks
  bool quality_regression = false;
  std::string quality_note;
  std::string remark;  // a changed draw path
  double dense_weight = 0;  // its weight on calibration-dense (calibration_weight); 0 without the ladder
  bool fitted_weight = false;  // dense_weight is the response model's exponent
  bool texture_rung = false;   // it samples a texture of its own: calibration-texture replaces the calibration
};

// The whole suite as one workload: in each round, the geometric mean over the matched cases of their
// per-round medians (each relative to its baseline median), divided by the round's calibration; the two
// runs' rounds are compared like a case's (Hodges-Lehmann ratio, Mann-Whitney U, in Holm's family), over
// every round, since a change of state moves the suite as a whole nearly as it moves the calibration.
// Measured on every pair of 56 pinned ci runs of one build (1540 pairs, scripts/bench_compare.sh runs):
// the suite's A/A ratio stayed within 0.961-1.044 whatever the states, while single cases reached 0.85
// and 1.14, so a slowdown that many cases share shows there when no case alone can be judged.
struct SuiteTest {
  size_t cases = 0;            // matched cases in it
  size_t rounds_base = 0, rounds_new = 0;  // rounds in which every one of them was measured
  double ratio = 0, ratio_lo = 0, ratio_hi = 0;  // calibrated, with its 95% interval
  double raw_ratio = 0;
  double calibration_ratio = 1;
  double p_value = 1;
  bool exact_p = false;
  double alpha_used = 0;
  bool significant = false;
  Verdict verdict = Verdict::Unreliable;
  std::string note;            // why it is unreliable, or which veto applied
};

struct Comparison {
  std::vector<CaseComparison> cases;
  std::vector<std::string> only_in_baseline, only_in_new;
  std::vector<TestedClock> clocks;  // which times were tested, and which gate
  double calibration_ratio = 1;  // median new / baseline of the calibration's frame times (whole runs)
  // The calibration ladder: each case divided by calibration^(1-w) calibration-dense^w per round, w by its
  // triangles (calibration_weight). Off, with the reason in calibration_note, when a run lacks the dense
  // calibration (runs from before it) or their sizes differ.
  bool ladder = false;
  double dense_calibration_ratio = NAN;  // like calibration_ratio, for calibration-dense
  double calibration_triangles = NAN, dense_triangles = NAN;
  // The cases with a texture of their own (texture_bytes > 0) take calibration-texture as the ladder's
  // low rung, when both runs measured it (texture_workload.h); texture_note says why not otherwise.
  bool texture_rung = false;
  double texture_calibration_ratio = NAN, texture_triangles = NAN;
  std::string texture_note;
  std::string calibration_note;
  size_t fitted_cases = 0;  // cases whose weight came from the response model
  double geomean_ratio = 1;      // of the matched cases' ratios (each case's deciding test)
  SuiteTest suite;
  size_t regressions = 0, improvements = 0, quality_regressions = 0, unreliable = 0;
  bool any_regression() const { return regressions > 0 || quality_regressions > 0 || suite.verdict == Verdict::Regression; }
};

// The clocks tested for two runs (SampleChoice). Throws InputError when cpu is asked for and a run
// lacks cpu_ms.
std::vector<TestedClock> resolve_samples(const RunData& baseline, const RunData& fresh, SampleChoice choice);

// Throws InputError when a run lacks what the comparison needs (e.g. a calibration row when calibrating).
Comparison compare_runs(const RunData& baseline, const RunData& fresh, const CompareOptions& options);

}  // namespace shadebench
