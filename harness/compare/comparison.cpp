#include "harness/compare/comparison.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "harness/compare/rank_tests.h"
#include "harness/input_error.h"
#include "harness/timing/stats.h"

namespace shadebench {

std::string to_string(Verdict v) {
  switch (v) {
    case Verdict::Unchanged: return "unchanged";
    case Verdict::Regression: return "REGRESSION";
    case Verdict::Improvement: return "improvement";
    case Verdict::Unreliable: return "unreliable";
  }
  return "?";
}

std::vector<double> round_medians(const std::vector<FrameSample>& frames) {
  std::map<uint32_t, std::vector<double>> by_round;
  for (const auto& f : frames) by_round[f.round].push_back(f.ms);
  std::vector<double> out;
  for (auto& [round, ms] : by_round) out.push_back(summarize(ms).median);
  return out;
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

SampleClock resolve_samples(const RunData& base, const RunData& fresh, SampleChoice choice) {
  if (choice == SampleChoice::Frame) return SampleClock::Frame;
  const bool cpu = has_cpu_times(base) && has_cpu_times(fresh);
  if (choice == SampleChoice::Cpu) {
    if (!cpu) throw InputError((has_cpu_times(base) ? fresh.dir : base.dir) + "/frames.csv: no cpu_ms for every frame (--samples cpu needs them)");
    return SampleClock::Cpu;
  }
  return cpu && software_wall_clock(base) && software_wall_clock(fresh) ? SampleClock::Cpu : SampleClock::Frame;
}

namespace {
double hl_ratio(const std::vector<double>& b, const std::vector<double>& n, ShiftEstimate* out = nullptr) {
  std::vector<double> lb, ln;
  for (double v : b) lb.push_back(std::log(v));
  for (double v : n) ln.push_back(std::log(v));
  ShiftEstimate hl = hodges_lehmann(lb, ln);
  if (out) *out = hl;
  return std::exp(hl.estimate);
}

// The compared rounds' values and states.
struct Kept {
  std::vector<double> values, frame_values, states;
};
Kept kept(const std::vector<RoundSample>& samples, const std::vector<RoundSample>& frame_samples, const std::vector<bool>& keep) {
  Kept k;
  for (size_t i = 0; i < samples.size(); ++i) {
    if (!keep[i]) continue;
    k.values.push_back(samples[i].value);
    if (i < frame_samples.size()) k.frame_values.push_back(frame_samples[i].value);
    if (std::isfinite(samples[i].state)) k.states.push_back(samples[i].state);
  }
  return k;
}
}  // namespace

Comparison compare_runs(const RunData& base, const RunData& fresh, const CompareOptions& o) {
  Comparison cmp;
  cmp.clock = resolve_samples(base, fresh, o.samples);
  static const std::vector<FrameSample> no_frames;
  const auto& cal_base = frames_of(base, "calibration");
  const auto& cal_new = frames_of(fresh, "calibration");
  if (o.calibrate && (cal_base.empty() || cal_new.empty()))
    throw InputError((cal_base.empty() ? base.dir : fresh.dir) + ": no calibration frames (use --no-calibration to compare raw times)");
  if (!cal_base.empty() && !cal_new.empty()) {
    std::vector<double> bm, nm;
    for (const auto& f : cal_base) bm.push_back(sample_of(f, cmp.clock));
    for (const auto& f : cal_new) nm.push_back(sample_of(f, cmp.clock));
    cmp.calibration_ratio = median_of(nm) / median_of(bm);
  }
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

  double log_sum = 0.0;
  size_t log_n = 0;
  for (const auto& [key, brow] : base_rows) {
    auto nit = new_rows.find(key);
    if (nit == new_rows.end()) continue;
    const auto& nrow = *nit->second;
    if (base.cell(*brow, "status") != "ok" || fresh.cell(nrow, "status") != "ok") continue;
    CaseComparison c;
    c.case_id = base.cell(*brow, "case");
    c.key = key;
    const std::string new_id = fresh.cell(nrow, "case");
    const std::string path_b = base.cell(*brow, "draw_path"), path_n = fresh.cell(nrow, "draw_path");
    if (path_b != path_n) c.note = "draw path " + path_b + " -> " + path_n;
    const auto& fb = frames_of(base, c.case_id);
    const auto& fn = frames_of(fresh, new_id);
    const auto& cb = o.calibrate ? cal_base : no_frames;
    const auto& cn = o.calibrate ? cal_new : no_frames;
    std::vector<RoundSample> sb = round_samples(fb, cb, cmp.clock), sn = round_samples(fn, cn, cmp.clock);
    std::vector<RoundSample> tb = round_samples(fb, cb, SampleClock::Frame), tn = round_samples(fn, cn, SampleClock::Frame);
    c.rounds_base = sb.size();
    c.rounds_new = sn.size();
    StateMatch m = match_states(sb, sn, o.calibrate ? o.state_tolerance : std::numeric_limits<double>::infinity());
    bool common_state = m.kept_base >= o.min_samples && m.kept_new >= o.min_samples;
    const bool enough_rounds = sb.size() >= o.min_samples && sn.size() >= o.min_samples;
    if (!common_state) {
      // Too few rounds in a common state (or at all): the numbers over all rounds, divided by the
      // run-level calibration ratio, are shown but not judged.
      if (o.calibrate && enough_rounds) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "only %zu/%zu and %zu/%zu rounds ran in a common machine state (calibration x%.2f)",
                      m.kept_base, sb.size(), m.kept_new, sn.size(), cmp.calibration_ratio);
        c.note += (c.note.empty() ? "" : "; ") + std::string(buf);
      }
      m = match_states(sb, sn, std::numeric_limits<double>::infinity());
    }
    Kept kb = kept(sb, tb, m.keep_base), kn = kept(sn, tn, m.keep_new);
    c.n_base = kb.values.size();
    c.n_new = kn.values.size();
    if (!kb.values.empty() && !kn.values.empty()) {
      ShiftEstimate hl;
      c.raw_ratio = hl_ratio(kb.values, kn.values, &hl);
      c.frame_ratio = hl_ratio(kb.frame_values, kn.frame_values);
      if (o.calibrate) {
        c.calibration_ratio = !common_state || kb.states.empty() || kn.states.empty() ? cmp.calibration_ratio
                                                                                     : hl_ratio(kb.states, kn.states);
      }
      c.ratio = c.raw_ratio / c.calibration_ratio;
      c.ratio_lo = std::exp(hl.lo) / c.calibration_ratio;
      c.ratio_hi = std::exp(hl.hi) / c.calibration_ratio;
      MannWhitney mw = mann_whitney(kb.values, kn.values);
      c.p_value = mw.p_two_sided;
      c.exact_p = mw.exact;
      log_sum += std::log(c.ratio);
      ++log_n;
      if (!common_state || !enough_rounds) c.verdict = Verdict::Unreliable;
    } else {
      c.verdict = Verdict::Unreliable;
    }
    if (c.verdict == Verdict::Unreliable && !enough_rounds)
      c.note += (c.note.empty() ? "" : "; ") + std::string("fewer than ") + std::to_string(o.min_samples) + " rounds a side";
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
  // Significance, with Holm's step-down over the cases that have samples: the k-th smallest of m
  // p-values is tested at alpha / (m - k + 1), stopping at the first that fails.
  std::vector<CaseComparison*> tested;
  for (auto& c : cmp.cases)
    if (c.verdict != Verdict::Unreliable) tested.push_back(&c);
  std::sort(tested.begin(), tested.end(), [](const auto* a, const auto* b) { return a->p_value < b->p_value; });
  bool still = true;
  for (size_t k = 0; k < tested.size(); ++k) {
    CaseComparison& c = *tested[k];
    c.alpha_used = o.family_wise ? o.alpha / static_cast<double>(tested.size() - k) : o.alpha;
    still = still && c.p_value < c.alpha_used;
    c.significant = o.family_wise ? still : c.p_value < o.alpha;
    // Both the raw and the calibrated ratio must pass the threshold: the calibration vetoes a change
    // that the whole machine shows, the raw ratio a change that only the calibration workload shows.
    if (c.significant && c.ratio > 1.0 + o.threshold && c.raw_ratio > 1.0 + o.threshold) c.verdict = Verdict::Regression;
    else if (c.significant && c.ratio < 1.0 - o.threshold && c.raw_ratio < 1.0 - o.threshold) c.verdict = Verdict::Improvement;
  }
  for (const auto& c : cmp.cases) {
    cmp.regressions += c.verdict == Verdict::Regression;
    cmp.improvements += c.verdict == Verdict::Improvement;
    cmp.unreliable += c.verdict == Verdict::Unreliable;
    cmp.quality_regressions += c.quality_regression;
  }
  cmp.geomean_ratio = log_n ? std::exp(log_sum / static_cast<double>(log_n)) : NAN;
  return cmp;
}

}  // namespace shadebench
