#pragma once
// Each case's response to the dense calibration, fitted from stored runs of one build (`shadebench
// fit-response`), for compare's divisor: calibration^(1-b) calibration-dense^b, b the case's fitted
// exponent, instead of the weight its triangle count gives (calibration_weight).
//
// Why: lightmapped cases of 1e3 and 1e4 triangles drift between runs at one calibration state, by up to
// 15-30%, in a way that follows the dense calibration's drift relative to the light one with about
// twice its amplitude (40 pinned ci runs: run-level correlation 0.72 for the four together; exponents
// fitted on one set of 20 runs were 1.4-2.6 and within 0.35 of those fitted on the other). No fixed
// workload has been found that drifts as they do (docs/ci.md), so their exponent is measured.
#include <map>
#include <string>
#include <vector>

#include "harness/compare/run_data.h"

namespace shadebench {

struct CaseResponse {
  double exponent = 0;  // b
  double stderr_ = 0;   // its standard error from the fit
  size_t runs = 0;
};

struct ResponseModel {
  std::string clock;  // the times it was fitted on: "cpu_ms" or "ms"
  std::map<std::string, CaseResponse> cases;  // by case id
};

// Least squares over the runs of log(case / calibration) on log(calibration-dense / calibration), each
// the median of the run's per-round medians. Needs at least kMinResponseRuns runs that measured both
// calibrations; throws InputError naming the run otherwise.
constexpr size_t kMinResponseRuns = 6;
ResponseModel fit_response(const std::vector<RunData>& runs);

std::string to_json(const ResponseModel& model);
ResponseModel load_response(const std::string& path);  // throws InputError naming the file and field
const CaseResponse* find_response(const ResponseModel& model, const std::string& case_id);

}  // namespace shadebench
