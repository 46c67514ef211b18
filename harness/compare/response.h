#pragma once
// Each case's response to the dense calibration, fitted from stored runs of one build (`shadebench
// fit-response`), for compare's divisor: low^(1-b) calibration-dense^b, b the case's fitted exponent and
// low its low rung (calibration, or calibration-texture for a case with a texture of its own), instead
// of the weight its triangle count gives (calibration_weight).
//
// Why: lightmapped cases of 1e3 and 1e4 triangles drifted between runs at one calibration state, by up
// to 15-30%, in a way that followed the dense calibration's drift relative to the light one with about
// twice its amplitude (40 pinned ci runs: run-level correlation 0.72; exponents fitted on one set of 20
// runs 1.4-2.6), but a fit an hour later gave 0.4-1.1. The texture calibration now follows that drift
// directly (texture_workload.h); the fit remains for what a runner's cases do that no rung follows.
#include <map>
#include <string>
#include <vector>

#include "harness/compare/run_data.h"

namespace shadebench {

struct CaseResponse {
  double exponent = 0;  // b
  double stderr_ = 0;   // its standard error from the fit
  size_t runs = 0;
  bool texture_rung = false;  // fitted against calibration-texture as the low rung (a textured case)
};

struct ResponseModel {
  std::string clock;  // the times it was fitted on: "cpu_ms" or "ms"
  std::map<std::string, CaseResponse> cases;  // by case id
};

// Least squares over the runs of log(case / low) on log(calibration-dense / low), each the median of the
// run's per-round medians; low is the case's low rung: calibration-texture for a case with a texture of
// its own (texture_bytes > 0) when every run measured it, else calibration (as compare divides). Needs at least kMinResponseRuns runs that measured both
// calibrations; throws InputError naming the run otherwise.
constexpr size_t kMinResponseRuns = 6;
ResponseModel fit_response(const std::vector<RunData>& runs);

std::string to_json(const ResponseModel& model);
ResponseModel load_response(const std::string& path);  // throws InputError naming the file and field
const CaseResponse* find_response(const ResponseModel& model, const std::string& case_id);

}  // namespace shadebench
