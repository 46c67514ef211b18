// The texture calibration (texture_workload.h) as compare's low rung for cases with a texture of their
// own, and fit-response against it.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "harness/compare/comparison.h"
#include "harness/compare/machine_state.h"
#include "harness/compare/response.h"
#include "harness/input_error.h"
#include "harness/output/atomic_file.h"
#include "tests/test_support.h"

namespace shadebench {
namespace {

struct TexturedCase {
  std::string id;
  int triangles;
  double ms;
  bool textured;
};

// 15 rounds: calibration 2 ms before every case, calibration-dense `dense_ms` opening each round,
// calibration-texture `texture_ms` before each textured case (as the runner measures them).
RunData textured_run(const std::vector<TexturedCase>& cases, double dense_ms, double texture_ms, bool with_texture, int seed,
                     bool wiggle_frames = true) {
  RunData r;
  r.dir = with_texture ? "textured-run" : "untextured-run";
  r.meta = {{"gl", {{"renderer", "llvmpipe"}, {"version", "4.5"}}}};
  r.results.header = {"case", "scene", "triangles", "lights", "variant", "width", "height", "backend", "color_format",
                      "status", "draw_path", "texture_bytes"};
  r.results.rows.push_back({"calibration", "calibration", "20449", "0", "calibration", "640", "360", "egl", "rgba8", "ok", "arrays", ""});
  r.results.rows.push_back({"calibration-dense", "calibration", "99224", "0", "calibration", "640", "360", "egl", "rgba8", "ok", "elements", ""});
  if (with_texture)
    r.results.rows.push_back({"calibration-texture", "calibration", "1008", "0", "calibration", "640", "360", "egl", "rgba8", "ok",
                              "elements", "5242880"});
  for (const auto& c : cases)
    r.results.rows.push_back({c.id, "spheres", std::to_string(c.triangles), "1", c.textured ? "lightmap" : "pixel", "640", "360",
                              "egl", "rgba8", "ok", "elements", c.textured ? "5242880" : "0"});
  uint32_t frame = 0;
  double t = 0.0;
  int k = 0;
  auto wiggle = [&] { return wiggle_frames ? 1.0 + 0.004 * std::sin(1.7 * k++ + 0.9 * seed) : 1.0; };  // no ties for the rank tests
  auto push = [&](const std::string& id, uint32_t round, int n, double ms) {
    for (int f = 0; f < n; ++f, t += 0.01) {
      const double v = ms * wiggle();
      r.frames[id].push_back({round, frame++, v, v, t});
    }
  };
  for (uint32_t round = 1; round <= 15; ++round) {
    push("calibration-dense", round, 5, dense_ms);
    for (const auto& c : cases) {
      push("calibration", round, 3, 2.0);
      if (with_texture && c.textured) push("calibration-texture", round, 3, texture_ms);
      push(c.id, round, 5, c.ms);
    }
  }
  return r;
}

using test::case_in;

TEST(TextureCalibration, TexturedCasesFollowItAndOthersDoNot) {
  // The machine slows texture lookups: the texture calibration and the lightmap by 15%, nothing else.
  const std::vector<TexturedCase> before = {{"lightmap", 1008, 4.0, true}, {"pixel", 1008, 5.0, false}};
  const std::vector<TexturedCase> after = {{"lightmap", 1008, 4.6, true}, {"pixel", 1008, 5.0, false}};
  const RunData base = textured_run(before, 10.0, 3.0, true, 1), drifted = textured_run(after, 10.0, 3.45, true, 2);
  Comparison c = compare_runs(base, drifted, {});
  EXPECT_TRUE(c.texture_rung) << c.texture_note;
  EXPECT_NEAR(c.texture_calibration_ratio, 1.15, 0.01);
  EXPECT_TRUE(case_in(c, "lightmap").texture_rung);
  EXPECT_FALSE(case_in(c, "pixel").texture_rung);
  EXPECT_NEAR(case_in(c, "lightmap").calibration_ratio, 1.15, 0.01);
  EXPECT_NEAR(case_in(c, "lightmap").ratio, 1.0, 0.01);
  EXPECT_EQ(case_in(c, "lightmap").verdict, Verdict::Unchanged);
  EXPECT_NEAR(case_in(c, "pixel").calibration_ratio, 1.0, 0.01);  // the light calibration did not move
  EXPECT_FALSE(c.any_regression());
  // With the calibration as every case's low rung, the drift reads as a regression of the lightmap.
  CompareOptions off;
  off.texture_calibration = false;
  Comparison o = compare_runs(base, drifted, off);
  EXPECT_FALSE(o.texture_rung);
  EXPECT_NE(o.texture_note.find("--no-texture-calibration"), std::string::npos) << o.texture_note;
  EXPECT_EQ(case_in(o, "lightmap").verdict, Verdict::Regression);
  EXPECT_NEAR(case_in(o, "lightmap").ratio, 1.15, 0.01);
}

TEST(TextureCalibration, ASlowerLightmapIsStillARegression) {
  const RunData base = textured_run({{"lightmap", 1008, 4.0, true}}, 10.0, 3.0, true, 1);
  const RunData slower = textured_run({{"lightmap", 1008, 4.6, true}}, 10.0, 3.0, true, 2);
  Comparison c = compare_runs(base, slower, {});
  EXPECT_EQ(case_in(c, "lightmap").verdict, Verdict::Regression);
  EXPECT_NEAR(case_in(c, "lightmap").ratio, 1.15, 0.01);
}

TEST(TextureCalibration, TheLadderRunsFromItsTrianglesToTheDenseOnes) {
  // A textured case of 9,992 triangles: w = ln(9992/1008) / ln(99224/1008) = 2.2938 / 4.5894 = 0.4998.
  // Texture calibration 3 -> 3.3 ms (1.1x), dense 10 -> 12 ms (1.2x): divisor ratio 1.1^0.5002 1.2^0.4998
  // = e^(0.5002 x 0.0953102 + 0.4998 x 0.1823216) = e^0.1387990 = 1.1489.
  const RunData base = textured_run({{"lightmap", 9992, 6.0, true}}, 10.0, 3.0, true, 1);
  const RunData drifted = textured_run({{"lightmap", 9992, 6.0 * 1.1489, true}}, 12.0, 3.3, true, 2);
  Comparison c = compare_runs(base, drifted, {});
  EXPECT_NEAR(case_in(c, "lightmap").dense_weight, 0.4998, 1e-4);
  EXPECT_NEAR(case_in(c, "lightmap").calibration_ratio, 1.1489, 0.005);
  EXPECT_NEAR(case_in(c, "lightmap").ratio, 1.0, 0.005);
  EXPECT_EQ(case_in(c, "lightmap").verdict, Verdict::Unchanged);
}

TEST(TextureCalibration, RunsWithoutTexturedCasesNeedNoNote) {
  const RunData a = textured_run({{"pixel", 1008, 5.0, false}}, 10.0, 3.0, false, 1);
  const RunData b = textured_run({{"pixel", 1008, 5.0, false}}, 10.0, 3.0, false, 2);
  Comparison c = compare_runs(a, b, {});
  EXPECT_TRUE(c.ladder);
  EXPECT_FALSE(c.texture_rung);
  EXPECT_EQ(c.texture_note, "");
}

TEST(TextureCalibration, RunsWithoutItFallBackWithANote) {
  const RunData old_run = textured_run({{"lightmap", 1008, 4.0, true}}, 10.0, 3.0, false, 1);
  const RunData fresh = textured_run({{"lightmap", 1008, 4.0, true}}, 10.0, 3.0, true, 2);
  Comparison c = compare_runs(old_run, fresh, {});
  EXPECT_TRUE(c.ladder);
  EXPECT_FALSE(c.texture_rung);
  EXPECT_NE(c.texture_note.find("untextured-run has no calibration-texture frames"), std::string::npos) << c.texture_note;
  EXPECT_FALSE(case_in(c, "lightmap").texture_rung);
  EXPECT_EQ(case_in(c, "lightmap").verdict, Verdict::Unchanged);
}

TEST(TextureCalibration, FitResponseUsesTheCaseLowRung) {
  // Six runs: texture calibration 3 e^(0.03 k) ms, dense 10 e^(0.02 k) ms, light 2 ms. The lightmap costs
  // texture x (dense/texture)^0.25 x 1.2, so against its low rung the exponent is exactly 0.25; the pixel
  // case costs 2 (dense/2)^0.5, so against the calibration it is 0.5.
  std::vector<RunData> runs;
  for (int k = 0; k < 6; ++k) {
    const double dense = 10.0 * std::exp(0.02 * k), texture = 3.0 * std::exp(0.03 * k);
    const double lightmap = 1.2 * texture * std::pow(dense / texture, 0.25), pixel = 2.0 * std::pow(dense / 2.0, 0.5);
    RunData r = textured_run({{"lightmap", 1008, lightmap, true}, {"pixel", 1008, pixel, false}}, dense, texture, true, 0, false);
    r.dir = "run" + std::to_string(k);
    runs.push_back(r);
  }
  const ResponseModel m = fit_response(runs);
  ASSERT_EQ(m.cases.size(), 2u);
  EXPECT_TRUE(m.cases.at("lightmap").texture_rung);
  EXPECT_NEAR(m.cases.at("lightmap").exponent, 0.25, 1e-9);
  EXPECT_FALSE(m.cases.at("pixel").texture_rung);
  EXPECT_NEAR(m.cases.at("pixel").exponent, 0.5, 1e-9);
  const std::string dir = test::temp_dir("texture_response");
  write_file_atomic(dir + "/r.json", to_json(m));
  EXPECT_NE(test::read_file(dir + "/r.json").find("\"low_rung\": \"calibration-texture\""), std::string::npos);
  EXPECT_TRUE(load_response(dir + "/r.json").cases.at("lightmap").texture_rung);
  // compare takes a fitted exponent only against the rung it was fitted on.
  const ResponseModel back = load_response(dir + "/r.json");
  CompareOptions with;
  with.response = &back;
  Comparison c = compare_runs(runs[0], runs[5], with);
  EXPECT_TRUE(case_in(c, "lightmap").fitted_weight);
  EXPECT_DOUBLE_EQ(case_in(c, "lightmap").dense_weight, back.cases.at("lightmap").exponent);
  EXPECT_NEAR(case_in(c, "lightmap").ratio, 1.0, 1e-9);
  with.texture_calibration = false;
  const Comparison other = compare_runs(runs[0], runs[5], with);
  const CaseComparison& other_rung = case_in(other, "lightmap");
  EXPECT_FALSE(other_rung.fitted_weight);
  EXPECT_NE(other_rung.remark.find("fitted exponent ignored: fitted against calibration-texture, divided by calibration"),
            std::string::npos) << other_rung.remark;
  // An unknown rung is refused, naming the field.
  std::ofstream(dir + "/bad.json") << R"({"format": "shadebench-response-1", "clock": "cpu_ms",
    "cases": {"x": {"dense_exponent": 1.0, "low_rung": "calibration-sparse"}}})";
  try {
    load_response(dir + "/bad.json");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cases.x.low_rung is 'calibration-sparse'"), std::string::npos) << e.what();
  }
  std::ofstream(dir + "/bad2.json") << R"({"format": "shadebench-response-1", "clock": "cpu_ms",
    "cases": {"x": {"dense_exponent": 1.0, "low_rung": 3}}})";
  try {
    load_response(dir + "/bad2.json");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cases.x.low_rung is not a string"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace shadebench
