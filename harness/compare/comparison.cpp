#include "harness/compare/comparison.h"

#include <algorithm>
#include <cmath>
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
}  // namespace

Comparison compare_runs(const RunData& base, const RunData& fresh, const CompareOptions& o) {
  Comparison cmp;
  {
    auto b = base.frames.find("calibration"), n = fresh.frames.find("calibration");
    if (o.calibrate && (b == base.frames.end() || n == fresh.frames.end()))
      throw InputError((b == base.frames.end() ? base.dir : fresh.dir) + ": no calibration frames (use --no-calibration to compare raw times)");
    if (b != base.frames.end() && n != fresh.frames.end()) {
      std::vector<double> bm, nm;
      for (const auto& f : b->second) bm.push_back(f.ms);
      for (const auto& f : n->second) nm.push_back(f.ms);
      cmp.calibration_ratio = median_of(nm) / median_of(bm);
    }
  }
  const double scale = o.calibrate ? cmp.calibration_ratio : 1.0;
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
    std::vector<double> bs = round_medians(frames_of(base, c.case_id)), ns = round_medians(frames_of(fresh, new_id));
    c.n_base = bs.size();
    c.n_new = ns.size();
    if (!bs.empty() && !ns.empty()) {
      std::vector<double> lb, ln;
      for (double v : bs) lb.push_back(std::log(v));
      for (double v : ns) ln.push_back(std::log(v));
      ShiftEstimate hl = hodges_lehmann(lb, ln);
      c.raw_ratio = std::exp(hl.estimate);
      c.ratio = c.raw_ratio / scale;
      c.ratio_lo = std::exp(hl.lo) / scale;
      c.ratio_hi = std::exp(hl.hi) / scale;
      MannWhitney mw = mann_whitney(bs, ns);
      c.p_value = mw.p_two_sided;
      c.exact_p = mw.exact;
      log_sum += std::log(c.ratio);
      ++log_n;
      if (c.n_base < o.min_samples || c.n_new < o.min_samples) c.verdict = Verdict::Unreliable;
    } else {
      c.verdict = Verdict::Unreliable;
    }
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
