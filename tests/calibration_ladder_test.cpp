// compare's calibration ladder: each case divided by the calibration and the dense calibration
// interpolated in log triangles (machine_state.h, calibration_weight).
#include <gtest/gtest.h>

#include <cmath>

#include "harness/compare/comparison.h"
#include "harness/compare/machine_state.h"
#include "harness/compare/response.h"
#include "harness/input_error.h"
#include "harness/output/atomic_file.h"
#include "tests/test_support.h"

namespace shadebench {
namespace {

TEST(CalibrationWeight, PlaceInLogTrianglesBetweenTheTwoCalibrations) {
  EXPECT_DOUBLE_EQ(calibration_weight(1008, 20449, 99224), 0.0);    // below the light one: clamped
  EXPECT_DOUBLE_EQ(calibration_weight(20449, 20449, 99224), 0.0);
  EXPECT_DOUBLE_EQ(calibration_weight(99224, 20449, 99224), 1.0);
  EXPECT_DOUBLE_EQ(calibration_weight(1e6, 20449, 99224), 1.0);     // above the dense one: clamped
  // ln(50000/20000) / ln(100000/20000) = ln 2.5 / ln 5 = 0.9162907 / 1.6094379 = 0.5693234.
  EXPECT_NEAR(calibration_weight(50000, 20000, 100000), 0.5693234, 1e-7);
  // The geometric mean of the two sizes sits half way.
  EXPECT_NEAR(calibration_weight(std::sqrt(20449.0 * 99224.0), 20449, 99224), 0.5, 1e-12);
  // No ladder to place it on: unknown sizes, or a dense calibration no denser than the light one.
  EXPECT_DOUBLE_EQ(calibration_weight(NAN, 20449, 99224), 0.0);
  EXPECT_DOUBLE_EQ(calibration_weight(50000, 20449, NAN), 0.0);
  EXPECT_DOUBLE_EQ(calibration_weight(50000, 20449, 20449), 0.0);
}

TEST(CalibrationWeight, DivisorBlendsTheRoundsCalibrations) {
  // One round: calibration frames 2 ms (median), dense 8 ms. state^(1-w) dense^w: w 0.5 -> sqrt(16) = 4.
  const std::vector<FrameSample> frames = {{1, 0, 5.0, 5.0, 0.0}};
  const std::vector<FrameSample> cal = {{1, 0, 1.9, 1.9, 0.0}, {1, 1, 2.0, 2.0, 0.0}, {1, 2, 2.1, 2.1, 0.0}};
  const std::vector<FrameSample> dense = {{1, 0, 8.0, 8.0, 0.0}, {1, 1, 7.0, 7.0, 0.0}, {1, 2, 9.0, 9.0, 0.0}};
  EXPECT_DOUBLE_EQ(round_samples(frames, cal, SampleClock::Frame).at(0).divisor, 2.0);
  EXPECT_DOUBLE_EQ(round_samples(frames, cal, SampleClock::Frame, {{&dense, 0.0}}).at(0).divisor, 2.0);
  EXPECT_DOUBLE_EQ(round_samples(frames, cal, SampleClock::Frame, {{&dense, 1.0}}).at(0).divisor, 8.0);
  EXPECT_NEAR(round_samples(frames, cal, SampleClock::Frame, {{&dense, 0.5}}).at(0).divisor, 4.0, 1e-12);
  const RoundSample s = round_samples(frames, cal, SampleClock::Frame, {{&dense, 0.25}}).at(0);
  EXPECT_DOUBLE_EQ(s.state, 2.0);  // the machine state stays the light calibration's
  // 2^0.75 8^0.25 = 2^0.75 2^0.75 = 2^1.5 = 2.8284271
  EXPECT_NEAR(s.divisor, 2.8284271, 1e-7);
  // A round without dense frames has no divisor when the case leans on them.
  const std::vector<FrameSample> other_round = {{2, 0, 8.0, 8.0, 0.0}};
  EXPECT_TRUE(std::isnan(round_samples(frames, cal, SampleClock::Frame, {{&other_round, 0.5}}).at(0).divisor));
  // Two parts: 2^0.5 8^0.25 4^0.25 = 2^(0.5 + 0.75 + 0.5) = 2^1.75 = 3.3635857.
  const std::vector<FrameSample> texture = {{1, 0, 4.0, 4.0, 0.0}};
  EXPECT_NEAR(round_samples(frames, cal, SampleClock::Frame, {{&dense, 0.25}, {&texture, 0.25}}).at(0).divisor, 3.3635857, 1e-7);
}

// A run of 15 rounds: calibration 2 ms, calibration-dense `dense_ms`, and cases of given triangles.
struct LadderCase {
  std::string id;
  int triangles;
  double ms;
};

RunData ladder_run(const std::vector<LadderCase>& cases, double dense_ms, bool with_dense, int seed) {
  RunData r;
  r.dir = with_dense ? "ladder" : "old-run";
  r.meta = {{"gl", {{"renderer", "llvmpipe"}, {"version", "4.5"}}}};
  r.results.header = {"case", "scene", "triangles", "lights", "variant", "width", "height", "backend", "color_format",
                      "status", "draw_path"};
  r.results.rows.push_back({"calibration", "calibration", "20449", "0", "calibration", "640", "360", "egl", "rgba8", "ok", "arrays"});
  if (with_dense)
    r.results.rows.push_back({"calibration-dense", "calibration", "99224", "0", "calibration", "640", "360", "egl", "rgba8", "ok", "elements"});
  for (const auto& c : cases)
    r.results.rows.push_back({c.id, "spheres", std::to_string(c.triangles), "1", "pixel", "640", "360", "egl", "rgba8", "ok", "elements"});
  uint32_t frame = 0;
  double t = 0.0;
  auto wiggle = [&](int k) { return 1.0 + 0.004 * std::sin(1.7 * k + 0.9 * seed); };  // no ties for the rank tests
  int k = 0;
  for (uint32_t round = 1; round <= 15; ++round) {
    if (with_dense)
      for (int f = 0; f < 5; ++f, t += 0.01) {
        const double ms = dense_ms * wiggle(k++);
        r.frames["calibration-dense"].push_back({round, frame++, ms, ms, t});
      }
    for (const auto& c : cases) {
      for (int f = 0; f < 3; ++f, t += 0.01) {
        const double ms = 2.0 * wiggle(k++);
        r.frames["calibration"].push_back({round, frame++, ms, ms, t});
      }
      for (int f = 0; f < 5; ++f, t += 0.01) {
        const double ms = c.ms * wiggle(k++);
        r.frames[c.id].push_back({round, frame++, ms, ms, t});
      }
    }
  }
  return r;
}

using test::case_in;

TEST(CalibrationLadder, HeavyCasesFollowTheDenseCalibration) {
  // The machine slows heavy geometry by 20% (the dense calibration and the 1e5-triangle case) and
  // leaves light work as it was: nothing changed in the code.
  const RunData base = ladder_run({{"light", 1008, 5.0}, {"heavy", 99992, 12.0}}, 10.0, true, 1);
  const RunData drifted = ladder_run({{"light", 1008, 5.0}, {"heavy", 99992, 14.4}}, 12.0, true, 2);
  Comparison c = compare_runs(base, drifted, {});
  EXPECT_TRUE(c.ladder);
  EXPECT_NEAR(c.dense_calibration_ratio, 1.2, 0.01);
  EXPECT_DOUBLE_EQ(case_in(c, "light").dense_weight, 0.0);
  EXPECT_DOUBLE_EQ(case_in(c, "heavy").dense_weight, 1.0);
  EXPECT_NEAR(case_in(c, "heavy").calibration_ratio, 1.2, 0.01);
  EXPECT_NEAR(case_in(c, "heavy").ratio, 1.0, 0.01);
  EXPECT_EQ(case_in(c, "heavy").verdict, Verdict::Unchanged);
  EXPECT_EQ(case_in(c, "light").verdict, Verdict::Unchanged);
  EXPECT_FALSE(c.any_regression());
  // Divided by the light calibration alone, the drift reads as a regression of the heavy case.
  CompareOptions single;
  single.dense_calibration = false;
  Comparison s = compare_runs(base, drifted, single);
  EXPECT_FALSE(s.ladder);
  EXPECT_NE(s.calibration_note.find("--no-dense-calibration"), std::string::npos);
  EXPECT_EQ(case_in(s, "heavy").verdict, Verdict::Regression);
  EXPECT_NEAR(case_in(s, "heavy").ratio, 1.2, 0.01);
}

TEST(CalibrationLadder, ASlowerHeavyCaseIsStillARegression) {
  const RunData base = ladder_run({{"light", 1008, 5.0}, {"heavy", 99992, 12.0}}, 10.0, true, 1);
  const RunData slower = ladder_run({{"light", 1008, 5.0}, {"heavy", 99992, 14.4}}, 10.0, true, 2);
  Comparison c = compare_runs(base, slower, {});
  EXPECT_TRUE(c.ladder);
  EXPECT_EQ(case_in(c, "heavy").verdict, Verdict::Regression);
  EXPECT_NEAR(case_in(c, "heavy").ratio, 1.2, 0.01);
  EXPECT_EQ(case_in(c, "light").verdict, Verdict::Unchanged);
}

TEST(CalibrationLadder, ACaseBetweenTheSizesTakesTheBlend) {
  // 45045 triangles, about the geometric mean of 20449 and 99224: weight 0.5. Dense 20% slower, the
  // case by sqrt(1.2) = 1.0954451: calibrated, unchanged.
  const RunData base = ladder_run({{"mid", 45045, 8.0}}, 10.0, true, 1);
  const RunData drifted = ladder_run({{"mid", 45045, 8.0 * 1.0954451}}, 12.0, true, 2);
  Comparison c = compare_runs(base, drifted, {});
  EXPECT_NEAR(case_in(c, "mid").dense_weight, 0.5, 1e-4);
  EXPECT_NEAR(case_in(c, "mid").calibration_ratio, 1.0954451, 0.005);
  EXPECT_NEAR(case_in(c, "mid").ratio, 1.0, 0.005);
  EXPECT_EQ(case_in(c, "mid").verdict, Verdict::Unchanged);
}

TEST(CalibrationLadder, RunsWithoutTheDenseCalibrationUseTheLightOne) {
  // A baseline from before the dense calibration: every case divided by the calibration alone, and the
  // note names the run that lacks it.
  const RunData old = ladder_run({{"light", 1008, 5.0}, {"heavy", 99992, 12.0}}, 10.0, false, 1);
  const RunData fresh = ladder_run({{"light", 1008, 5.0}, {"heavy", 99992, 12.0}}, 12.0, true, 2);
  Comparison c = compare_runs(old, fresh, {});
  EXPECT_FALSE(c.ladder);
  EXPECT_NE(c.calibration_note.find("old-run has no calibration-dense"), std::string::npos) << c.calibration_note;
  EXPECT_DOUBLE_EQ(case_in(c, "heavy").dense_weight, 0.0);
  EXPECT_NEAR(case_in(c, "heavy").ratio, 1.0, 0.01);
  EXPECT_FALSE(c.any_regression());
  // Calibrations of other sizes do not make a ladder either.
  RunData resized = fresh;
  resized.results.rows[1][2] = "150000";
  Comparison r = compare_runs(ladder_run({{"heavy", 99992, 12.0}}, 10.0, true, 1), resized, {});
  EXPECT_FALSE(r.ladder);
  EXPECT_NE(r.calibration_note.find("differ in size"), std::string::npos) << r.calibration_note;
}

// --- Fitted responses (response.h) -----------------------------------------------------------------

TEST(CalibrationResponse, FitRecoversTheExponentOfAnExactPowerLaw) {
  // Six runs: calibration 2 ms, calibration-dense 10 e^(0.02 k) ms; "follows" costs 2 e^0.5 (dense/2)^2, so
  // log(case/cal) = 0.5 + 2 log(dense/cal) exactly; "flat" costs 5 ms whatever the dense one does.
  std::vector<RunData> runs;
  for (int k = 0; k < 6; ++k) {
    const double dense = 10.0 * std::exp(0.02 * k);
    RunData r = ladder_run({{"follows", 1008, 2.0 * std::exp(0.5) * std::pow(dense / 2.0, 2.0)}, {"flat", 1008, 5.0}}, dense, true, 0);
    for (auto& [id, frames] : r.frames)  // no wiggle: exact medians
      for (auto& f : frames) f.ms = f.cpu_ms = id == "calibration" ? 2.0 : id == "calibration-dense" ? dense : id == "flat" ? 5.0
                                                : 2.0 * std::exp(0.5) * std::pow(dense / 2.0, 2.0);
    r.dir = "run" + std::to_string(k);
    runs.push_back(r);
  }
  const ResponseModel m = fit_response(runs);
  EXPECT_EQ(m.clock, "cpu_ms");
  ASSERT_EQ(m.cases.size(), 2u);
  EXPECT_NEAR(m.cases.at("follows").exponent, 2.0, 1e-9);
  EXPECT_NEAR(m.cases.at("follows").stderr_, 0.0, 1e-6);
  EXPECT_NEAR(m.cases.at("flat").exponent, 0.0, 1e-9);
  EXPECT_EQ(m.cases.at("flat").runs, 6u);
  // Written and read back.
  const std::string path = test::temp_dir("response") + "/response.json";
  write_file_atomic(path, to_json(m));
  const ResponseModel back = load_response(path);
  EXPECT_NEAR(back.cases.at("follows").exponent, 2.0, 1e-9);
  // Too few runs, or a run without the dense calibration: refused, naming what is missing.
  EXPECT_THROW(fit_response(std::vector<RunData>(runs.begin(), runs.begin() + 5)), InputError);
  std::vector<RunData> without = runs;
  without[3].frames.erase("calibration-dense");
  try {
    fit_response(without);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run3 has no calibration-dense"), std::string::npos) << e.what();
  }
}

TEST(CalibrationResponse, CompareDividesByTheFittedExponent) {
  // The dense calibration 20% slower and a 1e3-triangle case 1.2^2 = 1.44x slower, the light calibration
  // unchanged: by its triangles (w = 0) a regression; with its fitted exponent 2 the divisor is
  // 2^-1 12^2 / (2^-1 10^2) = 1.44 and the case is unchanged.
  const RunData base = ladder_run({{"textured", 1008, 5.0}}, 10.0, true, 1);
  const RunData drifted = ladder_run({{"textured", 1008, 5.0 * 1.44}}, 12.0, true, 2);
  Comparison plain = compare_runs(base, drifted, {});
  EXPECT_EQ(case_in(plain, "textured").verdict, Verdict::Regression);
  ResponseModel model;
  model.cases["textured"] = {2.0, 0.1, 20};
  CompareOptions o;
  o.response = &model;
  Comparison fitted = compare_runs(base, drifted, o);
  EXPECT_EQ(fitted.fitted_cases, 1u);
  EXPECT_TRUE(case_in(fitted, "textured").fitted_weight);
  EXPECT_DOUBLE_EQ(case_in(fitted, "textured").dense_weight, 2.0);
  EXPECT_NEAR(case_in(fitted, "textured").calibration_ratio, 1.44, 0.01);
  EXPECT_NEAR(case_in(fitted, "textured").ratio, 1.0, 0.01);
  EXPECT_EQ(case_in(fitted, "textured").verdict, Verdict::Unchanged);
  // A real slowdown of the case alone is still one.
  Comparison slower = compare_runs(base, ladder_run({{"textured", 1008, 6.0}}, 10.0, true, 2), o);
  EXPECT_EQ(case_in(slower, "textured").verdict, Verdict::Regression);
}

TEST(CalibrationResponse, BadResponseFilesAreRefused) {
  const std::string dir = test::temp_dir("badresponse");
  auto refused = [&](const std::string& text, const std::string& needle) {
    write_file_atomic(dir + "/r.json", text);
    try {
      load_response(dir + "/r.json");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  refused("not json", "not JSON");
  refused(R"({"format": "other"})", "field 'format'");
  refused(R"({"format": "shadebench-response-1"})", "no 'cases'");
  refused(R"({"format": "shadebench-response-1", "cases": {"a": {"dense_exponent": "x"}}})", "cases.a.dense_exponent");
  EXPECT_THROW(load_response(dir + "/missing.json"), InputError);
}

}  // namespace
}  // namespace shadebench
