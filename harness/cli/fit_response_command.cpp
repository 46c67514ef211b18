#include "harness/cli/fit_response_command.h"

#include <cstdio>

#include "harness/compare/response.h"
#include "harness/compare/run_data.h"
#include "harness/input_error.h"
#include "harness/output/atomic_file.h"

namespace shadebench {

std::string fit_response_usage() {
  return "usage: shadebench fit-response OUT.json RUN_DIR...\n"
         "  Fits, for every case that all the runs measured, the exponent b of low^(1-b)\n"
         "  calibration-dense^b that best explains its drift between the runs, low being the case's low\n"
         "  rung: calibration-texture for a case with a texture of its own when every run measured it,\n"
         "  else the calibration (least squares of log(case / low) on log(calibration-dense / low), each\n"
         "  the median of the run's per-round medians; CPU times where every run has them). Give it at least 6 runs of one build\n"
         "  and configuration from different times (e.g. the A/A runs of scripts/bench_compare.sh); then\n"
         "  `compare --response OUT.json` divides those cases by it instead of the weight their triangle\n"
         "  count gives. Refit when the machine, the build or the configuration changes.\n";
}

int run_fit_response(const std::vector<std::string>& args) {
  if (args.size() < 2) throw InputError("fit-response: needs OUT.json and the run folders (see shadebench fit-response --help)");
  std::vector<RunData> runs;
  for (size_t i = 1; i < args.size(); ++i) runs.push_back(load_run(args[i]));
  for (const auto& r : runs)
    if (r.renderer() != runs[0].renderer())
      throw InputError("fit-response: " + r.dir + " ran on '" + r.renderer() + "', " + runs[0].dir + " on '" + runs[0].renderer() + "'");
  const ResponseModel model = fit_response(runs);
  write_file_atomic(args[0], to_json(model));
  std::printf("%-44s %9s %8s  %s\n", "case", "exponent", "stderr", "low rung");
  for (const auto& [id, r] : model.cases)
    std::printf("%-44s %9.3f %8.3f  %s\n", id.c_str(), r.exponent, r.stderr_, r.texture_rung ? "calibration-texture" : "calibration");
  std::printf("%zu cases fitted over %zu runs (%s); written to %s\n", model.cases.size(), runs.size(), model.clock.c_str(),
              args[0].c_str());
  return 0;
}

}  // namespace shadebench
