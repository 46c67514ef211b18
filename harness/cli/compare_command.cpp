#include "harness/cli/compare_command.h"

#include <cmath>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "harness/cli/parse.h"
#include "harness/compare/comparison.h"
#include "harness/input_error.h"
#include "harness/output/atomic_file.h"

namespace shadebench {

std::string compare_usage() {
  return R"(usage: shadebench compare BASELINE_DIR NEW_DIR [options]
Matches the cases of two run folders by configuration and judges each one:
  regression   significant (Mann-Whitney U, two-sided, Holm-corrected) and the calibrated median ratio
               new/baseline exceeds 1 + threshold; improvement likewise below 1 - threshold; else unchanged;
               unreliable with fewer than 9 samples on a side (use --preset ci, 9 rounds)
  quality      interior RMSE grown by more than 1% relative, or NaN/Inf pixels gained: a regression
               whatever the time
Samples are the per-round medians (frames within a round are serially correlated; interleaved rounds
are close to independent). The ratio (Hodges-Lehmann on the log samples, with its 95% interval) is
shown raw and divided by the calibration ratio new/baseline; a regression needs both past the
threshold, so that drift of the whole machine, or of the calibration alone, is not one.
  --threshold PCT          default 5
  --alpha P                default 0.01
  --no-calibration         raw per-round medians
  --per-case-alpha         test each case at alpha (default: Holm's correction over the cases, so that
                           alpha bounds the chance of any false alarm in the whole comparison)
  --allow-renderer-change  compare runs on different GL renderers or versions
  --json FILE              also write the comparison as JSON
Exit status: 0 nothing regressed, 1 a case regressed, 2 bad input.
)";
}

int run_compare(const std::vector<std::string>& args) {
  CompareOptions o;
  bool allow_renderer_change = false;
  std::string json_path;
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
    } else if (a == "--no-calibration") o.calibrate = false;
    else if (a == "--per-case-alpha") o.family_wise = false;
    else if (a == "--allow-renderer-change") allow_renderer_change = true;
    else if (a == "--json") json_path = value();
    else if (!a.empty() && a[0] == '-') throw InputError("compare: unknown option '" + a + "'");
    else dirs.push_back(a);
  }
  if (dirs.size() != 2) throw InputError("compare: needs BASELINE_DIR and NEW_DIR (see shadebench compare --help)");
  RunData base = load_run(dirs[0]), fresh = load_run(dirs[1]);
  if (base.renderer() != fresh.renderer() && !allow_renderer_change)
    throw InputError("compare: the renderer differs: '" + base.renderer() + "' in " + dirs[0] + ", '" + fresh.renderer() +
                     "' in " + dirs[1] + " (--allow-renderer-change to compare anyway)");
  Comparison c = compare_runs(base, fresh, o);

  std::printf("baseline: %s\nnew:      %s\nrenderer: %s%s\n", dirs[0].c_str(), dirs[1].c_str(), fresh.renderer().c_str(),
              base.renderer() != fresh.renderer() ? " (changed)" : "");
  std::printf("samples: per-round medians%s; calibration ratio new/baseline %.3f; alpha %.3g%s, threshold %.3g%%\n\n",
              o.calibrate ? "; ratio = raw / calibration ratio" : " (raw)", c.calibration_ratio, o.alpha,
              o.family_wise ? " over all cases (Holm)" : " per case", o.threshold * 100);
  std::printf("%-44s %4s %4s %9s %9s %19s %9s  %s\n", "case", "n_b", "n_n", "raw", "ratio", "95% interval", "p", "verdict");
  for (const auto& k : c.cases) {
    std::string verdict = to_string(k.verdict);
    if (k.quality_regression) verdict += " + QUALITY (" + k.quality_note + ")";
    std::printf("%-44s %4zu %4zu %9.4f %9.4f [%8.4f, %8.4f] %9.2g  %s\n", k.case_id.c_str(), k.n_base, k.n_new, k.raw_ratio,
                k.ratio, k.ratio_lo, k.ratio_hi, k.p_value, verdict.c_str());
  }
  for (const auto& id : c.only_in_baseline) std::printf("only in baseline: %s\n", id.c_str());
  for (const auto& id : c.only_in_new) std::printf("only in new:      %s\n", id.c_str());
  std::printf("\n%zu matched cases: geometric mean ratio %.4f; %zu regression(s), %zu quality regression(s), %zu improvement(s), %zu unreliable\n",
              c.cases.size(), c.geomean_ratio, c.regressions, c.quality_regressions, c.improvements, c.unreliable);
  if (c.unreliable) std::printf("note: %zu case(s) have fewer than %zu samples a side: their verdicts are unreliable\n", c.unreliable, o.min_samples);

  if (!json_path.empty()) {
    nlohmann::json j = {{"baseline", dirs[0]}, {"new", dirs[1]}, {"renderer_baseline", base.renderer()},
                        {"renderer_new", fresh.renderer()}, {"calibrated", o.calibrate}, {"threshold", o.threshold},
                        {"alpha", o.alpha}, {"calibration_ratio", c.calibration_ratio}, {"geomean_ratio", c.geomean_ratio},
                        {"regressions", c.regressions}, {"quality_regressions", c.quality_regressions},
                        {"improvements", c.improvements}, {"unreliable", c.unreliable},
                        {"only_in_baseline", c.only_in_baseline}, {"only_in_new", c.only_in_new}};
    j["samples"] = "per-round medians (the test runs on raw samples; ratio = raw ratio / calibration ratio)";
    j["cases"] = nlohmann::json::array();
    for (const auto& k : c.cases)
      j["cases"].push_back({{"case", k.case_id}, {"n_baseline", k.n_base}, {"n_new", k.n_new}, {"raw_ratio", k.raw_ratio},
                            {"ratio", k.ratio}, {"ratio_lo", k.ratio_lo}, {"ratio_hi", k.ratio_hi}, {"p", k.p_value},
                            {"p_exact", k.exact_p}, {"alpha_used", k.alpha_used}, {"significant", k.significant}, {"verdict", to_string(k.verdict)},
                            {"quality_regression", k.quality_regression}, {"quality_note", k.quality_note}});
    write_file_atomic(json_path, j.dump(2) + "\n");
  }
  return c.any_regression() ? 1 : 0;
}

}  // namespace shadebench
