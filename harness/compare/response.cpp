#include "harness/compare/response.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "harness/compare/comparison.h"
#include "harness/compare/machine_state.h"
#include "harness/input_error.h"
#include "harness/timing/stats.h"

namespace shadebench {
namespace {
// The median over rounds of the per-round medians of one case's frames on a clock; NaN without frames.
double run_median(const RunData& run, const std::string& id, SampleClock clock) {
  auto it = run.frames.find(id);
  if (it == run.frames.end() || it->second.empty()) return NAN;
  std::vector<double> per_round;
  for (const RoundSample& r : round_samples(it->second, {}, clock)) per_round.push_back(r.value);
  return summarize(std::move(per_round)).median;
}

bool all_cpu_times(const std::vector<RunData>& runs) {
  for (const auto& run : runs)
    for (const auto& [id, frames] : run.frames)
      for (const auto& f : frames)
        if (!std::isfinite(f.cpu_ms)) return false;
  return true;
}
}  // namespace

ResponseModel fit_response(const std::vector<RunData>& runs) {
  if (runs.size() < kMinResponseRuns)
    throw InputError("fit-response: needs at least " + std::to_string(kMinResponseRuns) + " runs, got " + std::to_string(runs.size()));
  ResponseModel model;
  const SampleClock clock = all_cpu_times(runs) ? SampleClock::Cpu : SampleClock::Frame;
  model.clock = column_of(clock);
  // Per run: the calibrations, and whether every run has the texture one.
  std::vector<double> cal, dense, texture;
  bool have_texture = true;
  for (const auto& run : runs) {
    const double c = run_median(run, "calibration", clock), d = run_median(run, "calibration-dense", clock);
    if (!(c > 0) || !(d > 0))
      throw InputError("fit-response: " + run.dir + " has no " + (c > 0 ? "calibration-dense" : "calibration") + " frames");
    cal.push_back(c);
    dense.push_back(d);
    texture.push_back(run_median(run, "calibration-texture", clock));
    have_texture = have_texture && texture.back() > 0;
  }
  // Every case that every run measured.
  for (const auto& row : runs[0].results.rows) {
    const std::string id = runs[0].cell(row, "case");
    if (runs[0].cell(row, "variant") == "calibration") continue;
    const bool textured = have_texture && has_own_texture(runs[0], row);
    const std::vector<double>& low = textured ? texture : cal;
    std::vector<double> x, y;
    for (size_t k = 0; k < runs.size(); ++k) {
      const double v = run_median(runs[k], id, clock);
      if (!(v > 0)) break;
      y.push_back(std::log(v / low[k]));
      x.push_back(std::log(dense[k] / low[k]));
    }
    if (y.size() != runs.size()) continue;
    const double n = static_cast<double>(y.size());
    double mx = 0, my = 0;
    for (size_t i = 0; i < y.size(); ++i) mx += x[i] / n, my += y[i] / n;
    double sxx = 0, sxy = 0;
    for (size_t i = 0; i < y.size(); ++i) sxx += (x[i] - mx) * (x[i] - mx), sxy += (x[i] - mx) * (y[i] - my);
    if (!(sxx > 0)) throw InputError("fit-response: the runs' dense calibration never moved against the low rung (no spread to fit on)");
    CaseResponse r;
    r.exponent = sxy / sxx;
    double sse = 0;
    for (size_t i = 0; i < y.size(); ++i) {
      const double e = y[i] - my - r.exponent * (x[i] - mx);
      sse += e * e;
    }
    r.stderr_ = std::sqrt(sse / (n - 2.0) / sxx);
    r.runs = y.size();
    r.texture_rung = textured;
    model.cases[id] = r;
  }
  return model;
}

std::string to_json(const ResponseModel& model) {
  nlohmann::json j = {{"format", "shadebench-response-1"}, {"clock", model.clock}, {"cases", nlohmann::json::object()}};
  for (const auto& [id, r] : model.cases) j["cases"][id] = {{"dense_exponent", r.exponent}, {"stderr", r.stderr_}, {"runs", r.runs},
                         {"low_rung", r.texture_rung ? "calibration-texture" : "calibration"}};
  return j.dump(2) + "\n";
}

ResponseModel load_response(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("--response: cannot read '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  nlohmann::json j = nlohmann::json::parse(ss.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError(path + ": not JSON");
  if (j.value("format", "") != "shadebench-response-1")
    throw InputError(path + ": field 'format' is not 'shadebench-response-1' (write it with shadebench fit-response)");
  ResponseModel model;
  model.clock = j.value("clock", "");
  if (!j.contains("cases") || !j["cases"].is_object()) throw InputError(path + ": no 'cases' object");
  for (auto it = j["cases"].begin(); it != j["cases"].end(); ++it) {
    const auto& c = it.value();
    if (!c.is_object() || !c.contains("dense_exponent") || !c["dense_exponent"].is_number() ||
        !std::isfinite(c["dense_exponent"].get<double>()))
      throw InputError(path + ": cases." + it.key() + ".dense_exponent is missing or not a finite number");
    CaseResponse r;
    r.exponent = c["dense_exponent"].get<double>();
    r.stderr_ = c.value("stderr", 0.0);
    r.runs = c.value("runs", size_t{0});
    if (c.contains("low_rung") && !c["low_rung"].is_string())
      throw InputError(path + ": cases." + it.key() + ".low_rung is not a string (known: calibration, calibration-texture)");
    const std::string rung = c.value("low_rung", std::string("calibration"));
    if (rung != "calibration" && rung != "calibration-texture")
      throw InputError(path + ": cases." + it.key() + ".low_rung is '" + rung + "' (known: calibration, calibration-texture)");
    r.texture_rung = rung == "calibration-texture";
    model.cases[it.key()] = r;
  }
  return model;
}

const CaseResponse* find_response(const ResponseModel& model, const std::string& case_id) {
  auto it = model.cases.find(case_id);
  return it == model.cases.end() ? nullptr : &it->second;
}

}  // namespace shadebench
