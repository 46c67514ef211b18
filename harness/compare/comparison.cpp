#include "harness/compare/comparison.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "harness/compare/rank_tests.h"
#include "harness/compare/suite.h"
#include "harness/input_error.h"
#include "harness/timing/stats.h"

namespace shadebench {

const char* column_of(SampleClock clock) { return clock == SampleClock::Cpu ? "cpu_ms" : "ms"; }

std::string to_string(Verdict v) {
  switch (v) {
    case Verdict::Unchanged: return "unchanged";
    case Verdict::Regression: return "REGRESSION";
    case Verdict::Improvement: return "improvement";
    case Verdict::Unreliable: return "unreliable";
  }
  return "?";
}

namespace {
const std::vector<FrameSample>& frames_of(const RunData& run, const std::string& case_id) {
  static const std::vector<FrameSample> none;
  auto it = run.frames.find(case_id);
  return it == run.frames.end() ? none : it->second;
}

double median_of(std::vector<double> v) { return v.empty() ? NAN : summarize(std::move(v)).median; }

double number_or_nan(const std::string& s) {
  if (s.empty()) return NAN;
  try {
    return std::stod(s);
  } catch (const std::exception&) {
    return NAN;
  }
}

bool has_cpu_times(const RunData& run) {
  for (const auto& [id, frames] : run.frames)
    for (const auto& f : frames)
      if (!std::isfinite(f.cpu_ms)) return false;
  return !run.frames.empty();
}

bool software_wall_clock(const RunData& run) {
  const auto& m = run.meta;
  return m.contains("gl") && m["gl"].value("software_rasteriser", false) && m.contains("config") &&
         m["config"].value("clock_resolved", "") == "wall";
}
}  // namespace

bool operator==(const TestedClock& a, const TestedClock& b) { return a.clock == b.clock && a.gates == b.gates; }

std::vector<TestedClock> resolve_samples(const RunData& base, const RunData& fresh, SampleChoice choice) {
  const TestedClock frame{SampleClock::Frame, true}, cpu{SampleClock::Cpu, true};
  if (choice == SampleChoice::Frame) return {frame};
  const bool have_cpu = has_cpu_times(base) && has_cpu_times(fresh);
  if (choice == SampleChoice::Cpu || choice == SampleChoice::Both) {
    if (!have_cpu)
      throw InputError((has_cpu_times(base) ? fresh.dir : base.dir) + "/frames.csv: no cpu_ms for every frame (--samples cpu and both need them)");
    if (choice == SampleChoice::Cpu) return {cpu};
    return {frame, cpu};
  }
  // Auto. Measured with scripts/bench_compare.sh on four sets of ten A/A pairs of single-process runs
  // (4% state tolerance): gating on the CPU time raised 1 false alarm in 40 pairs (a case 10% costlier
  // in every round of one process) and flagged an 8% slowdown of every case on 22 of the other 23 pairs
  // it judged; gating on either clock judged more pairs but raised a false alarm from the wall clock in
  // sets where the CPU time raised none.
  if (have_cpu && software_wall_clock(base) && software_wall_clock(fresh)) return {{SampleClock::Frame, false}, cpu};
  return {frame};
}

namespace {
double hl_ratio(const std::vector<double>& b, const std::vector<double>& n, ShiftEstimate* out = nullptr) {
  ShiftEstimate hl = hodges_lehmann_log(b, n);
  if (out) *out = hl;
  return std::exp(hl.estimate);
}

// One case on one clock: the rounds in a common machine state, their ratio and the test.
// The calibration frames of both runs, and the case's other calibrations with its weights on them.
struct CalibrationFrames {
  const std::vector<FrameSample>& base;
  const std::vector<FrameSample>& fresh;
  std::vector<CalibrationPart> parts_base, parts_new;  // the case's other calibrations and weights
};

ClockTest test_clock(const std::vector<FrameSample>& fb, const std::vector<FrameSample>& fn, const CalibrationFrames& cal,
                     SampleClock clock, const CompareOptions& o) {
  ClockTest t;
  t.clock = clock;
  std::vector<RoundSample> sb = round_samples(fb, cal.base, clock, cal.parts_base),
                           sn = round_samples(fn, cal.fresh, clock, cal.parts_new);
  t.rounds_base = sb.size();
  t.rounds_new = sn.size();
  const double every = std::numeric_limits<double>::infinity();
  StateMatch m = match_states(sb, sn, o.calibrate ? o.state_tolerance : every);
  const bool enough_rounds = sb.size() >= o.min_samples && sn.size() >= o.min_samples;
  t.judged = m.kept_base >= o.min_samples && m.kept_new >= o.min_samples;
  if (!t.judged) {
    // Too few rounds in a common state (or at all): the numbers over every round, divided by the
    // calibration's ratio over the same rounds. With enough rounds a side they are still tested, on
    // each run's rounds around its state nearest the other's (nearest_states), against the wider
    // cross-state margin (CompareOptions::cross_state_exponent), so that a gross regression does not
    // pass because the machine changed state between the runs.
    t.across_states = enough_rounds && o.calibrate && o.cross_state_exponent >= 0;
    char buf[200];
    if (!enough_rounds) std::snprintf(buf, sizeof buf, "fewer than %zu rounds a side", o.min_samples);
    else std::snprintf(buf, sizeof buf, "only %zu/%zu and %zu/%zu rounds ran in a common machine state", m.kept_base,
                       sb.size(), m.kept_new, sn.size());
    t.note = buf;
    if (t.across_states) {
      m = nearest_states(sb, sn, o.state_tolerance, o.min_samples);
      if (m.kept_base == 0 || m.kept_new == 0) {
        t.across_states = false;
        const char* which = m.kept_base == 0 && m.kept_new == 0 ? "neither run held a"
                            : m.kept_base == 0                    ? "the baseline run held no"
                                                                  : "the new run held no";
        std::snprintf(buf, sizeof buf, "; %s machine state for %zu rounds, so not judged across states either", which, o.min_samples);
        t.note += buf;
      }
    }
    if (!t.across_states) m = match_states(sb, sn, every);
  }
  auto usable = [](double x) { return std::isfinite(x) && x > 0; };
  std::vector<double> vb, vn, stb, stn;  // the kept rounds' values, and their divisors where known
  for (size_t i = 0; i < sb.size(); ++i)
    if (m.keep_base[i]) {
      vb.push_back(sb[i].value);
      if (usable(sb[i].divisor)) stb.push_back(sb[i].divisor);
    }
  for (size_t i = 0; i < sn.size(); ++i)
    if (m.keep_new[i]) {
      vn.push_back(sn[i].value);
      if (usable(sn[i].divisor)) stn.push_back(sn[i].divisor);
    }
  t.n_base = vb.size();
  t.n_new = vn.size();
  if (vb.empty() || vn.empty()) {
    t.judged = false;
    t.verdict = Verdict::Unreliable;
    return t;
  }
  if (o.calibrate && !stb.empty() && !stn.empty()) t.calibration_ratio = hl_ratio(stb, stn);
  ShiftEstimate hl;
  t.raw_ratio = hl_ratio(vb, vn, &hl);
  t.ratio = t.raw_ratio / t.calibration_ratio;
  t.ratio_lo = std::exp(hl.lo) / t.calibration_ratio;
  t.ratio_hi = std::exp(hl.hi) / t.calibration_ratio;
  MannWhitney mw = mann_whitney(vb, vn);
  t.p_value = mw.p_two_sided;
  t.exact_p = mw.exact;
  t.cutoff = 1.0 + o.threshold;
  if (t.across_states) {
    const double c = std::max(t.calibration_ratio, 1.0 / t.calibration_ratio);
    t.cutoff *= std::pow(c, o.cross_state_exponent);
    char buf[96];
    std::snprintf(buf, sizeof buf, "; judged across states: a change must pass %.0f%%", (t.cutoff - 1.0) * 100.0);
    t.note += buf;
  }
  if (!t.judged) t.verdict = Verdict::Unreliable;
  return t;
}
}  // namespace

Comparison compare_runs(const RunData& base, const RunData& fresh, const CompareOptions& o) {
  Comparison cmp;
  cmp.clocks = resolve_samples(base, fresh, o.samples);
  static const std::vector<FrameSample> no_frames;
  const auto& cal_base = frames_of(base, "calibration");
  const auto& cal_new = frames_of(fresh, "calibration");
  if (o.calibrate && (cal_base.empty() || cal_new.empty()))
    throw InputError((cal_base.empty() ? base.dir : fresh.dir) + ": no calibration frames (use --no-calibration to compare raw times)");
  auto whole_run_ratio = [](const std::vector<FrameSample>& b, const std::vector<FrameSample>& n) {
    std::vector<double> bm, nm;
    for (const auto& f : b) bm.push_back(f.ms);
    for (const auto& f : n) nm.push_back(f.ms);
    return median_of(nm) / median_of(bm);
  };
  if (!cal_base.empty() && !cal_new.empty()) cmp.calibration_ratio = whole_run_ratio(cal_base, cal_new);
  // The calibration ladder, when both runs measured the dense calibration of one size.
  const auto& dense_base = frames_of(base, "calibration-dense");
  const auto& dense_new = frames_of(fresh, "calibration-dense");
  auto triangles_of = [](const RunData& run, const char* id) {
    const auto* row = run.row(id);
    return row ? number_or_nan(run.cell(*row, "triangles")) : NAN;
  };
  cmp.calibration_triangles = triangles_of(base, "calibration");
  cmp.dense_triangles = triangles_of(base, "calibration-dense");
  if (o.calibrate) {
    if (dense_base.empty() || dense_new.empty())
      cmp.calibration_note = (dense_base.empty() ? base.dir : fresh.dir) + " has no calibration-dense frames: every case divided by the calibration alone";
    else if (triangles_of(fresh, "calibration") != cmp.calibration_triangles || triangles_of(fresh, "calibration-dense") != cmp.dense_triangles)
      cmp.calibration_note = "the runs' calibrations differ in size: every case divided by the calibration alone";
    else if (!o.dense_calibration)
      cmp.calibration_note = "--no-dense-calibration: every case divided by the calibration alone";
    else
      cmp.ladder = true;
  }
  if (cmp.ladder) cmp.dense_calibration_ratio = whole_run_ratio(dense_base, dense_new);
  const auto& texture_base = frames_of(base, "calibration-texture");
  const auto& texture_new = frames_of(fresh, "calibration-texture");
  bool any_textured = false;  // a case of the baseline with a texture of its own: only then is a missing rung news
  for (const auto& r : base.results.rows)
    any_textured = any_textured || (base.cell(r, "variant") != "calibration" && has_own_texture(base, r));
  if (cmp.ladder && any_textured) {
    if (texture_base.empty() || texture_new.empty())
      cmp.texture_note = (texture_base.empty() ? base.dir : fresh.dir) + " has no calibration-texture frames: textured cases divided like the others";
    else if (triangles_of(fresh, "calibration-texture") != triangles_of(base, "calibration-texture"))
      cmp.texture_note = "the runs' texture calibrations differ in size: textured cases divided like the others";
    else if (!o.texture_calibration)
      cmp.texture_note = "--no-texture-calibration: textured cases divided like the others";
    else
      cmp.texture_rung = true;
  }
  if (cmp.texture_rung) cmp.texture_calibration_ratio = whole_run_ratio(texture_base, texture_new);
  cmp.texture_triangles = triangles_of(base, "calibration-texture");
  // Match by configuration.
  std::map<std::string, const std::vector<std::string>*> base_rows, new_rows;
  for (const auto& r : base.results.rows)
    if (base.cell(r, "variant") != "calibration") base_rows[case_key(base, r)] = &r;
  for (const auto& r : fresh.results.rows)
    if (fresh.cell(r, "variant") != "calibration") new_rows[case_key(fresh, r)] = &r;
  for (const auto& [key, row] : base_rows)
    if (!new_rows.count(key)) cmp.only_in_baseline.push_back(base.cell(*row, "case"));
  for (const auto& [key, row] : new_rows)
    if (!base_rows.count(key)) cmp.only_in_new.push_back(fresh.cell(*row, "case"));

  SuiteInput suite_input;
  for (const auto& [key, brow] : base_rows) {
    auto nit = new_rows.find(key);
    if (nit == new_rows.end()) continue;
    const auto& nrow = *nit->second;
    if (base.cell(*brow, "status") != "ok" || fresh.cell(nrow, "status") != "ok") continue;
    CaseComparison c;
    c.case_id = base.cell(*brow, "case");
    c.key = key;
    const std::string path_b = base.cell(*brow, "draw_path"), path_n = fresh.cell(nrow, "draw_path");
    if (path_b != path_n) c.remark = "draw path " + path_b + " -> " + path_n;
    const auto& fb = frames_of(base, c.case_id);
    const auto& fn = frames_of(fresh, fresh.cell(nrow, "case"));
    c.dense_weight = cmp.ladder ? calibration_weight(number_or_nan(base.cell(*brow, "triangles")), cmp.calibration_triangles, cmp.dense_triangles) : 0.0;
    c.texture_rung = cmp.texture_rung && has_own_texture(base, *brow) && has_own_texture(fresh, nrow);
    if (c.texture_rung)  // the ladder from the texture calibration's triangles to the dense one's
      c.dense_weight = calibration_weight(number_or_nan(base.cell(*brow, "triangles")), cmp.texture_triangles, cmp.dense_triangles);
    // A fitted exponent holds only against the low rung it was fitted on.
    const CaseResponse* r = cmp.ladder && o.response ? find_response(*o.response, c.case_id) : nullptr;
    if (r && r->texture_rung == c.texture_rung) {
      c.dense_weight = r->exponent;
      c.fitted_weight = true;
      ++cmp.fitted_cases;
    } else if (r) {
      c.remark += std::string(c.remark.empty() ? "" : "; ") + "fitted exponent ignored: fitted against " +
                  (r->texture_rung ? "calibration-texture" : "calibration") + ", divided by " +
                  (c.texture_rung ? "calibration-texture" : "calibration");
    }
    CalibrationFrames cal{o.calibrate ? cal_base : no_frames, o.calibrate ? cal_new : no_frames, {}, {}};
    if (cmp.ladder && c.dense_weight != 0.0) cal.parts_base.push_back({&dense_base, c.dense_weight}), cal.parts_new.push_back({&dense_new, c.dense_weight});
    if (c.texture_rung && c.dense_weight != 1.0) {
      // The texture calibration takes the light one's share: calibration-texture^(1-w) calibration-dense^w.
      cal.parts_base.push_back({&texture_base, 1.0 - c.dense_weight});
      cal.parts_new.push_back({&texture_new, 1.0 - c.dense_weight});
    }
    for (const TestedClock& k : cmp.clocks) {
      c.tests.push_back(test_clock(fb, fn, cal, k.clock, o));
      c.tests.back().gates = k.gates;
    }
    const SampleClock suite_clock = std::find_if(cmp.clocks.begin(), cmp.clocks.end(), [](const TestedClock& k) { return k.gates; })->clock;
    suite_input.base.push_back(round_samples(fb, cal.base, suite_clock, cal.parts_base));
    suite_input.fresh.push_back(round_samples(fn, cal.fresh, suite_clock, cal.parts_new));
    // Quality gate: interior RMSE growth, or NaN/Inf pixels gained, whatever the time.
    double rb = number_or_nan(base.cell(*brow, "interior_rmse")), rn = number_or_nan(fresh.cell(nrow, "interior_rmse"));
    if (std::isfinite(rb) && std::isfinite(rn) && rn > rb * (1.0 + o.quality_tolerance) && rn - rb > 1e-12) {
      c.quality_regression = true;
      char buf[96];
      std::snprintf(buf, sizeof buf, "interior_rmse %.3g -> %.3g", rb, rn);
      c.quality_note = buf;
    }
    for (const char* col : {"nan_pixels", "inf_pixels"}) {
      double b = number_or_nan(base.cell(*brow, col)), n = number_or_nan(fresh.cell(nrow, col));
      if (std::isfinite(n) && n > (std::isfinite(b) ? b : 0.0)) {
        c.quality_regression = true;
        c.quality_note += std::string(c.quality_note.empty() ? "" : "; ") + col + " " +
                          (std::isfinite(b) ? std::to_string(static_cast<long>(b)) : "?") + " -> " + std::to_string(static_cast<long>(n));
      }
    }
    cmp.cases.push_back(std::move(c));
  }
  // Significance, with Holm's step-down over every gating test that was judged and the suite's: the
  // k-th smallest of m p-values is tested at alpha / (m - k + 1), stopping at the first that fails.
  struct Tested {
    double p;
    double* alpha_used;
    bool* significant;
  };
  std::vector<ClockTest*> tested;
  std::vector<Tested> family;
  for (auto& c : cmp.cases)
    for (auto& t : c.tests)
      if ((t.judged || t.across_states) && t.gates) tested.push_back(&t), family.push_back({t.p_value, &t.alpha_used, &t.significant});
  const bool suite_tested = prepare_suite(cmp.suite, suite_input, o);
  if (suite_tested) family.push_back({cmp.suite.p_value, &cmp.suite.alpha_used, &cmp.suite.significant});
  std::stable_sort(family.begin(), family.end(), [](const Tested& a, const Tested& b) { return a.p < b.p; });
  bool still = true;
  for (size_t k = 0; k < family.size(); ++k) {
    *family[k].alpha_used = o.family_wise ? o.alpha / static_cast<double>(family.size() - k) : o.alpha;
    still = still && family[k].p < *family[k].alpha_used;
    *family[k].significant = o.family_wise ? still : family[k].p < o.alpha;
  }
  if (suite_tested) judge_suite(cmp.suite, o);
  for (ClockTest* tp : tested) {
    ClockTest& t = *tp;
    // Both the raw and the calibrated ratio must pass the threshold: the calibration vetoes a change
    // that the whole machine shows, the raw ratio a change that only the calibration workload shows.
    // Across states the ratio must pass the wider cutoff (test_clock); an improvement mirrors it.
    const double widen = t.cutoff / (1.0 + o.threshold);
    if (t.significant && t.ratio > t.cutoff && t.raw_ratio > 1.0 + o.threshold) t.verdict = Verdict::Regression;
    else if (t.significant && t.ratio < (1.0 - o.threshold) / widen && t.raw_ratio < 1.0 - o.threshold) t.verdict = Verdict::Improvement;
  }
  double log_sum = 0.0;
  size_t log_n = 0;
  for (auto& c : cmp.cases) {
    // The case's verdict: a regression on a gating clock; else an improvement; unreliable when no
    // gating clock could be judged. Its headline numbers are the deciding test's.
    const ClockTest* decider = nullptr;
    bool any_judged = false;
    for (const auto& t : c.tests) {
      if (!t.gates) continue;
      if (!decider || (t.judged && !decider->judged)) decider = &t;  // unchanged shows a judged test
      any_judged = any_judged || t.judged;
    }
    for (const auto& t : c.tests)
      if (t.gates && t.verdict == Verdict::Regression && (decider->verdict != Verdict::Regression || t.p_value < decider->p_value))
        decider = &t;
    if (decider->verdict != Verdict::Regression)
      for (const auto& t : c.tests)
        if (t.gates && t.verdict == Verdict::Improvement) decider = &t;
    const Verdict verdict = decider->verdict == Verdict::Regression || decider->verdict == Verdict::Improvement
                                ? decider->verdict
                                : any_judged ? Verdict::Unchanged : Verdict::Unreliable;
    static_cast<ClockTest&>(c) = *decider;
    c.verdict = verdict;
    if (c.ratio > 0 && std::isfinite(c.ratio)) log_sum += std::log(c.ratio), ++log_n;
    cmp.regressions += c.verdict == Verdict::Regression;
    cmp.improvements += c.verdict == Verdict::Improvement;
    cmp.unreliable += c.verdict == Verdict::Unreliable;
    cmp.quality_regressions += c.quality_regression;
  }
  cmp.geomean_ratio = log_n ? std::exp(log_sum / static_cast<double>(log_n)) : NAN;
  return cmp;
}

}  // namespace shadebench
