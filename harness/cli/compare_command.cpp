#include "harness/cli/compare_command.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>

#include <nlohmann/json.hpp>

#include "harness/cli/parse.h"
#include "harness/compare/comparison.h"
#include "harness/input_error.h"
#include "harness/output/atomic_file.h"

namespace shadebench {

std::string compare_usage() {
  return R"(usage: shadebench compare BASELINE_DIR [BASELINE_DIR...] NEW_DIR [options]
Matches the cases of two run folders by configuration and judges each one. Several baseline folders
(runs of one configuration, e.g. the last three on main) are pooled: their rounds all count, so a new
run on a machine that changes speed states is more likely to find its state among them; status and
quality come from the first.
  regression   significant (Mann-Whitney U, two-sided, Holm-corrected) and the calibrated median ratio
               new/baseline exceeds 1 + threshold; improvement likewise below 1 - threshold; else unchanged;
               unreliable with fewer than 9 samples on a side (use --preset ci: 15 rounds)
  quality      interior RMSE grown by more than 1% relative, or NaN/Inf pixels gained: a regression
               whatever the time
Samples are per-round medians (frames within a round are serially correlated; interleaved rounds are
close to independent): of the process's CPU time per frame (cpu_ms) on a software renderer timed by
the wall clock, since there the other tenants of the cores stretch the wall time but not the work
(the frame times are shown beside); else of the frame times. Only the rounds that ran in a common
machine state are compared: a round's state is the median of its calibration frames (a burst before
every case), and rounds within the state tolerance of a level both runs share are kept (the cases respond to a change of state very differently, so no
calibration ratio cancels one). The ratio (Hodges-Lehmann on the log samples, with its 95% interval)
is shown raw and divided by the calibration ratio over the same rounds; a regression needs both past
the threshold. A case with fewer than 9 rounds a side in a common state is unreliable: each run's
rounds around its state nearest the other's are still tested, and a regression there must pass
(1 + threshold) c, where c is the calibration ratio (or 1/c) between them, because the cases respond
to a state change from c^0.24 to c^1.9 (measured here); smaller changes are not judged.
Calibration ladder: a run also measures calibration-dense (99,224 indexed triangles, once per round);
each case is divided per round by calibration^(1-w) calibration-dense^w, w its triangles' place
between the two in log triangles (0 at or below 20,449, 1 at or above 99,224), because the heavy
cases drift between runs apart from the light calibration (measured here). Runs without it (older
versions) are divided by the calibration alone. A case with a texture of its own (texture_bytes > 0:
the lightmaps, and every case of a scene with an albedo texture) takes calibration-texture, a frozen lightmap-like draw of 1,008 triangles, as its low
rung instead of the calibration (t after w in the table): the lightmaps drift between runs apart from
every untextured workload, and that one follows them (measured here).
  suite        all matched cases as one workload: per round the geometric mean of their medians
               (each relative to its baseline median) over the round's calibration, compared over
               every round like a case (in Holm's family); a slowdown shared by many cases shows
               there even across machine states, which move the suite nearly as they move the
               calibration (A/A ratio within 0.961-1.044 on 1540 pairs of pinned runs here, single
               cases 0.85-1.14); the raw ratio's veto applies where the runs share a state; needs
               8 cases and 9 rounds a side that measured every case
  --threshold PCT          default 5
  --alpha P                default 0.01
  --samples WHICH          auto (default: cpu_ms gates on a software renderer timed by the wall
                           clock, ms shown beside; elsewhere ms), cpu, frame (ms, the run's clock),
                           or both (a regression on either gates)
  --state-tolerance PCT    how far apart two rounds' calibrations may lie and still count as one
                           machine state (default 4; inf keeps every round, dividing by the calibration)
  --cross-state-exponent K the power of c above (default 1); off: no verdict across states
  --no-calibration         raw per-round medians of every round
  --no-dense-calibration   divide every case by the calibration alone (no ladder)
  --no-texture-calibration keep the calibration as the low rung of textured cases too
  --response FILE          the exponents on the dense calibration fitted by shadebench fit-response:
                           the cases in it are divided by low^(1-b) calibration-dense^b, low their
                           low rung (the calibration, or calibration-texture for textured cases)
  --no-suite               no verdict on the suite
  --per-case-alpha         test each case at alpha (default: Holm's correction over the cases, so that
                           alpha bounds the chance of any false alarm in the whole comparison)
  --allow-renderer-change  compare runs on different GL renderers or versions
  --allow-cpu-change       compare runs that could use different numbers of CPUs (run --cpus)
  --json FILE              also write the comparison as JSON
Exit status: 0 nothing regressed, 1 a case or the suite regressed, 2 bad input (also: renderer or
number of CPUs differs).
)";
}

int run_compare(const std::vector<std::string>& args) {
  CompareOptions o;
  bool allow_renderer_change = false, allow_cpu_change = false;
  std::string json_path, response_path;
  std::vector<std::string> dirs;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw InputError(a + ": missing value");
      return args[++i];
    };
    if (a == "--threshold") {
      o.threshold = parse_number(a, value()) / 100.0;
      if (o.threshold < 0) throw InputError("--threshold: must not be negative");
    } else if (a == "--alpha") {
      o.alpha = parse_number(a, value());
      if (!(o.alpha > 0 && o.alpha < 1)) throw InputError("--alpha: must lie in (0, 1)");
    } else if (a == "--samples") {
      const std::string& v = value();
      if (v == "auto") o.samples = SampleChoice::Auto;
      else if (v == "cpu") o.samples = SampleChoice::Cpu;
      else if (v == "frame") o.samples = SampleChoice::Frame;
      else if (v == "both") o.samples = SampleChoice::Both;
      else throw InputError("--samples: unknown value '" + v + "' (auto, cpu, frame or both)");
    } else if (a == "--state-tolerance") {
      const std::string& v = value();
      o.state_tolerance = v == "inf" ? std::numeric_limits<double>::infinity() : parse_number(a, v) / 100.0;
      if (!(o.state_tolerance >= 0)) throw InputError("--state-tolerance: must not be negative");
    } else if (a == "--cross-state-exponent") {
      const std::string& v = value();
      o.cross_state_exponent = v == "off" ? -1.0 : parse_number(a, v);
      if (v != "off" && !(o.cross_state_exponent >= 0 && o.cross_state_exponent <= 10))
        throw InputError("--cross-state-exponent: " + v + " is out of range [0, 10] (or off)");
    } else if (a == "--no-calibration") o.calibrate = false;
    else if (a == "--no-dense-calibration") o.dense_calibration = false;
    else if (a == "--no-texture-calibration") o.texture_calibration = false;
    else if (a == "--response") response_path = value();
    else if (a == "--no-suite") o.min_suite_cases = 0;
    else if (a == "--per-case-alpha") o.family_wise = false;
    else if (a == "--allow-renderer-change") allow_renderer_change = true;
    else if (a == "--allow-cpu-change") allow_cpu_change = true;
    else if (a == "--json") json_path = value();
    else if (!a.empty() && a[0] == '-') throw InputError("compare: unknown option '" + a + "'");
    else dirs.push_back(a);
  }
  if (dirs.size() < 2) throw InputError("compare: needs BASELINE_DIR and NEW_DIR (see shadebench compare --help)");
  const std::string new_dir = dirs.back();
  dirs.pop_back();
  std::vector<RunData> baselines;
  for (const auto& d : dirs) baselines.push_back(load_run(d));
  RunData base = pool_runs(baselines), fresh = load_run(new_dir);
  std::string base_dirs;
  for (const auto& d : dirs) base_dirs += (base_dirs.empty() ? "" : ", ") + d;
  if (base.renderer() != fresh.renderer() && !allow_renderer_change)
    throw InputError("compare: the renderer differs: '" + base.renderer() + "' in " + dirs[0] + ", '" + fresh.renderer() +
                     "' in " + new_dir + " (--allow-renderer-change to compare anyway)");
  if (base.cpu_count() != fresh.cpu_count() && !allow_cpu_change)
    throw InputError("compare: the runs could use different numbers of CPUs: " + std::to_string(base.cpu_count()) + " in " +
                     dirs[0] + ", " + std::to_string(fresh.cpu_count()) + " in " + new_dir +
                     " (meta.json cpu.affinity; llvmpipe's worker threads follow it; --allow-cpu-change to compare anyway)");
  ResponseModel response;
  if (!response_path.empty()) {
    response = load_response(response_path);
    o.response = &response;
  }
  Comparison c = compare_runs(base, fresh, o);

  std::printf("baseline: %s\nnew:      %s\nrenderer: %s%s\n", base_dirs.c_str(), new_dir.c_str(), fresh.renderer().c_str(),
              base.renderer() != fresh.renderer() ? " (changed)" : "");
  std::string clocks;
  for (const TestedClock& k : c.clocks)
    clocks += std::string(clocks.empty() ? "" : " and ") + column_of(k.clock) + (k.gates ? "" : " (shown, not gating)");
  size_t gating = 0;
  for (const TestedClock& k : c.clocks) gating += k.gates;
  std::printf("samples: per-round medians of %s%s; %s; alpha %.3g%s, threshold %.3g%%\n", clocks.c_str(),
              gating > 1 ? " (a regression on either is one)" : "",
              o.calibrate ? "rounds in a common machine state, ratio = raw / their calibration ratio" : "every round, raw",
              o.alpha, o.family_wise ? " over all tests (Holm)" : " per test", o.threshold * 100);
  std::printf("calibration ratio new/baseline over the whole runs (ms): %.3f", c.calibration_ratio);
  if (c.ladder) {
    std::printf("; calibration-dense %.3f\ncalibration ladder: each case divided by calibration (%.0f triangles) and "
                "calibration-dense (%.0f) interpolated in log triangles (w: its weight on the dense one)\n",
                c.dense_calibration_ratio, c.calibration_triangles, c.dense_triangles);
    if (c.texture_rung)
      std::printf("textured cases (t after w): calibration-texture (ratio %.3f) in the calibration's place\n", c.texture_calibration_ratio);
    else if (!c.texture_note.empty())
      std::printf("note: %s\n", c.texture_note.c_str());
    if (o.response)
      std::printf("response model %s: %zu of %zu cases take their fitted exponent as w\n", response_path.c_str(), c.fitted_cases,
                  c.cases.size());
    std::printf("\n");
  } else
    std::printf("\n%s%s", c.calibration_note.empty() ? "" : ("note: " + c.calibration_note + "\n").c_str(), "\n");
  std::printf("%-44s %5s %-6s %5s %5s %7s %7s %7s %19s %8s  %s\n", "case", "w", "clock", "n_b", "n_n", "calib", "raw",
              "ratio", "95% interval", "p", "verdict");
  for (const auto& k : c.cases) {
    for (size_t i = 0; i < k.tests.size(); ++i) {
      const ClockTest& t = k.tests[i];
      std::string verdict = t.gates ? to_string(t.verdict) : "-";
      if (!t.note.empty()) verdict += " (" + t.note + ")";
      if (i + 1 == k.tests.size()) {
        if (k.tests.size() > 1) verdict += "  => " + to_string(k.verdict);
        if (k.quality_regression) verdict += " + QUALITY (" + k.quality_note + ")";
        if (!k.remark.empty()) verdict += " [" + k.remark + "]";
      }
      const std::string nb = std::to_string(t.n_base) + "/" + std::to_string(t.rounds_base);
      const std::string nn = std::to_string(t.n_new) + "/" + std::to_string(t.rounds_new);
      char wbuf[12] = "";
      if (i == 0) std::snprintf(wbuf, sizeof wbuf, "%.2f%s", k.dense_weight, k.texture_rung ? "t" : "");
      std::printf("%-44s %5s %-6s %5s %5s %7.4f %7.4f %7.4f [%7.4f, %7.4f] %8.2g  %s\n", i == 0 ? k.case_id.c_str() : "",
                  wbuf, column_of(t.clock), nb.c_str(), nn.c_str(), t.calibration_ratio, t.raw_ratio, t.ratio, t.ratio_lo,
                  t.ratio_hi, t.p_value, verdict.c_str());
    }
  }
  for (const auto& id : c.only_in_baseline) std::printf("only in baseline: %s\n", id.c_str());
  for (const auto& id : c.only_in_new) std::printf("only in new:      %s\n", id.c_str());
  const SuiteTest& st = c.suite;
  std::string suite_verdict = to_string(st.verdict);
  if (!st.note.empty()) suite_verdict += " (" + st.note + ")";
  std::printf("\nsuite: %zu cases, %zu/%zu rounds, calib %.4f, raw %.4f, ratio %.4f [%.4f, %.4f], p %.2g => %s\n", st.cases,
              st.rounds_base, st.rounds_new, st.calibration_ratio, st.raw_ratio, st.ratio, st.ratio_lo, st.ratio_hi, st.p_value,
              suite_verdict.c_str());
  std::printf("%zu matched cases: geometric mean ratio %.4f; %zu regression(s), %zu quality regression(s), %zu improvement(s), %zu unreliable; suite %s\n",
              c.cases.size(), c.geomean_ratio, c.regressions, c.quality_regressions, c.improvements, c.unreliable,
              to_string(st.verdict).c_str());
  std::printf("n_b, n_n: rounds compared / measured; calib: the calibration's ratio over those rounds%s\n",
              c.ladder ? " (the case's blend of both)" : "");
  if (c.unreliable)
    std::printf("note: %zu case(s) have fewer than %zu rounds a side in a common machine state: their verdicts are unreliable%s\n",
                c.unreliable, o.min_samples,
                o.calibrate && o.cross_state_exponent >= 0 ? " (only a change past the margin in their note is judged)" : "");

  if (!json_path.empty()) {
    nlohmann::json j = {{"baseline", dirs}, {"new", new_dir}, {"renderer_baseline", base.renderer()},
                        {"renderer_new", fresh.renderer()}, {"calibrated", o.calibrate}, {"threshold", o.threshold},
                        {"alpha", o.alpha}, {"calibration_ratio", c.calibration_ratio}, {"geomean_ratio", c.geomean_ratio},
                        {"calibration_ladder", c.ladder}, {"calibration_note", c.calibration_note},
                        {"dense_calibration_ratio", c.ladder ? nlohmann::json(c.dense_calibration_ratio) : nlohmann::json(nullptr)},
                        {"texture_calibration", c.texture_rung}, {"texture_note", c.texture_note},
                        {"texture_calibration_ratio", c.texture_rung ? nlohmann::json(c.texture_calibration_ratio) : nlohmann::json(nullptr)},
                        {"regressions", c.regressions}, {"quality_regressions", c.quality_regressions},
                        {"improvements", c.improvements}, {"unreliable", c.unreliable},
                        {"only_in_baseline", c.only_in_baseline}, {"only_in_new", c.only_in_new}};
    j["samples"] = "per-round medians of " + clocks;
    j["suite"] = {{"cases", st.cases}, {"rounds_baseline", st.rounds_base}, {"rounds_new", st.rounds_new},
                  {"ratio", st.ratio}, {"ratio_lo", st.ratio_lo}, {"ratio_hi", st.ratio_hi}, {"raw_ratio", st.raw_ratio},
                  {"calibration_ratio", st.calibration_ratio}, {"p", st.p_value}, {"p_exact", st.exact_p},
                  {"alpha_used", st.alpha_used}, {"significant", st.significant}, {"verdict", to_string(st.verdict)},
                  {"note", st.note}};
    j["cross_state_exponent"] = o.cross_state_exponent >= 0 ? nlohmann::json(o.cross_state_exponent) : nlohmann::json("off");
    j["state_tolerance"] = std::isinf(o.state_tolerance) ? nlohmann::json("inf") : nlohmann::json(o.state_tolerance);
    j["cases"] = nlohmann::json::array();
    for (const auto& k : c.cases) {
      nlohmann::json tests = nlohmann::json::array();
      for (const auto& t : k.tests)
        tests.push_back({{"clock", column_of(t.clock)}, {"gates", t.gates}, {"n_baseline", t.n_base}, {"n_new", t.n_new},
                         {"rounds_baseline", t.rounds_base}, {"rounds_new", t.rounds_new}, {"judged", t.judged},
                         {"across_states", t.across_states}, {"cutoff", t.cutoff},
                         {"calibration_ratio", t.calibration_ratio}, {"raw_ratio", t.raw_ratio}, {"ratio", t.ratio},
                         {"ratio_lo", t.ratio_lo}, {"ratio_hi", t.ratio_hi}, {"p", t.p_value}, {"p_exact", t.exact_p},
                         {"alpha_used", t.alpha_used}, {"significant", t.significant}, {"verdict", to_string(t.verdict)},
                         {"note", t.note}});
      j["cases"].push_back({{"case", k.case_id}, {"verdict", to_string(k.verdict)}, {"clock", column_of(k.clock)},
                            {"ratio", k.ratio}, {"raw_ratio", k.raw_ratio}, {"p", k.p_value}, {"remark", k.remark},
                            {"dense_weight", k.dense_weight}, {"fitted_weight", k.fitted_weight}, {"texture_rung", k.texture_rung},
                            {"quality_regression", k.quality_regression}, {"quality_note", k.quality_note}, {"tests", tests}});
    }
    write_file_atomic(json_path, j.dump(2) + "\n");
  }
  return c.any_regression() ? 1 : 0;
}

}  // namespace shadebench
