// Lists and ranges on the command line; the CSV writer and reader.
#include <gtest/gtest.h>

#include <cmath>

#include "harness/app/cli/parse.h"
#include "harness/app/cli/run_options.h"
#include "harness/core/input_error.h"
#include "harness/core/csv.h"
#include "harness/app/run_folder/results.h"

namespace shadebench {
namespace {

TEST(Parse, CountsListsAndGeometricRanges) {
  EXPECT_EQ(parse_count("--t", "1e6"), 1000000u);
  EXPECT_EQ(parse_count("--t", "2.5e3"), 2500u);
  EXPECT_EQ(parse_count_list("--t", "1,8,64"), (std::vector<size_t>{1, 8, 64}));
  EXPECT_EQ(parse_count_list("--t", "1e3..1e6x10"), (std::vector<size_t>{1000, 10000, 100000, 1000000}));
  EXPECT_EQ(parse_count_list("--l", "1..64x4"), (std::vector<size_t>{1, 4, 16, 64}));
  EXPECT_EQ(parse_count_list("--l", "1..10x3"), (std::vector<size_t>{1, 3, 9}));
  EXPECT_EQ(parse_count_list("--l", "2,1..4x2"), (std::vector<size_t>{2, 1, 2, 4}));
  auto sizes = parse_size_list("--size", "640x360,1280x720");
  ASSERT_EQ(sizes.size(), 2u);
  EXPECT_EQ(sizes[1].width, 1280);
  EXPECT_EQ(sizes[1].height, 720);
}

TEST(Parse, BadValuesNameTheOptionAndTheValue) {
  auto expect_bad = [](auto f, const std::string& needle) {
    try {
      f();
      ADD_FAILURE() << "accepted: " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_bad([] { parse_count("--frames", "-3"); }, "--frames: '-3': must not be negative");
  expect_bad([] { parse_count("--frames", "ten"); }, "--frames: 'ten': not a number");
  expect_bad([] { parse_count("--frames", "1.5"); }, "whole number");
  expect_bad([] { parse_count("--frames", "nan"); }, "not a finite number");
  expect_bad([] { parse_count_list("--triangles", "1e3..1e6"); }, "needs a factor");
  expect_bad([] { parse_count_list("--triangles", "1e6..1e3x10"); }, "ends below its start");
  expect_bad([] { parse_count_list("--triangles", "1e3..1e6x1"); }, "factor must exceed 1");
  expect_bad([] { parse_count_list("--triangles", "1,,2"); }, "empty list item");
  expect_bad([] { parse_size_list("--size", "0x0"); }, "at least 1");
  expect_bad([] { parse_size_list("--size", "640"); }, "WIDTHxHEIGHT");
}

TEST(RunOptions, PresetsHaveTheDesignedCaseCounts) {
  auto count = [](const std::string& preset) {
    RunOptions o = parse_run_options({"--preset", preset});
    return o.triangles.size() * o.lights.size() * o.sizes.size() * o.variants.size() * o.scenes.size();
  };
  EXPECT_EQ(count("quick"), 24u);
  EXPECT_EQ(count("default"), 48u);
  EXPECT_EQ(count("ci"), 24u);
  EXPECT_GT(parse_run_options({"--preset", "ci"}).rounds, parse_run_options({"--preset", "quick"}).rounds);
  RunOptions o = parse_run_options({"--preset", "quick", "--lights", "64", "--frames", "7"});
  EXPECT_EQ(o.lights, (std::vector<size_t>{64}));  // explicit options override the preset
  EXPECT_EQ(o.frames, 7u);
  EXPECT_EQ(o.triangles.size(), 3u);
}

TEST(Csv, RoundTripsQuotesCommasAndNewlines) {
  CsvTable t;
  t.header = {"case", "note", "value"};
  t.rows = {{"a", "plain", "1"}, {"b,c", "say \"hi\"\nthen go", ""}, {"d", "", "inf"}};
  std::string text = to_csv(t);
  CsvTable back = parse_csv(text, "test");
  EXPECT_EQ(back.header, t.header);
  EXPECT_EQ(back.rows, t.rows);
  EXPECT_EQ(back.column("note"), 1);
  EXPECT_EQ(back.column("missing"), -1);
}

TEST(Csv, MalformedInputIsAnErrorWithItsRow) {
  EXPECT_THROW(parse_csv("a,b\n1,2,3\n", "x.csv"), std::runtime_error);
  EXPECT_THROW(parse_csv("a,b\n\"1,2\n", "x.csv"), std::runtime_error);
  EXPECT_THROW(parse_csv("", "x.csv"), std::runtime_error);
}

TEST(Csv, NumbersRoundTripAndSpellNonFinites) {
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(std::stod(format_number(1.0 / 3.0)), 1.0 / 3.0);
  EXPECT_EQ(format_number(INFINITY), "inf");
  EXPECT_EQ(format_number(-INFINITY), "-inf");
  EXPECT_EQ(format_number(NAN), "nan");
}

TEST(ResultsCsv, HeaderStartsWithDesignsColumnsInOrder) {
  const std::vector<std::string> design = {
      "case", "scene", "triangles", "lights", "variant", "width", "height", "backend", "renderer", "clock",
      "color_format", "frames", "frame_ms_median", "frame_ms_mean", "frame_ms_p95", "frame_ms_p99",
      "frame_ms_min", "frame_ms_max", "frame_ms_stddev", "frame_ms_cv", "frame_ms_ci_lo", "frame_ms_ci_hi",
      "outliers", "gpu_ms_median", "compile_ms", "upload_ms", "bake_ms", "texture_bytes", "geometry_bytes",
      "lights_shaded_avg", "coverage", "rmse", "psnr_db", "mae", "ssim", "flip_mean", "max_abs_err",
      "max_abs_err_x", "max_abs_err_y", "interior_rmse", "interior_psnr_db", "coverage_mismatch_pixels",
      "nan_pixels", "inf_pixels", "status", "note"};
  const auto& cols = results_columns();
  ASSERT_GE(cols.size(), design.size());
  for (size_t i = 0; i < design.size(); ++i) EXPECT_EQ(cols[i], design[i]);
}

TEST(ResultsCsv, StatisticsOfTheFramesLandInTheRow) {
  CaseRecord r;
  r.id = "x";
  for (uint32_t i = 0; i < 10; ++i) r.frames.push_back({1 + i / 5, i, static_cast<double>(i + 1)});
  CsvTable t = results_table({r});
  ASSERT_EQ(t.rows.size(), 1u);
  auto cell = [&](const char* c) { return t.rows[0][t.column(c)]; };
  EXPECT_EQ(cell("frames"), "10");
  EXPECT_EQ(cell("frame_ms_median"), "5.5");
  EXPECT_EQ(cell("frame_ms_ci_lo"), "2");
  EXPECT_EQ(cell("frame_ms_ci_hi"), "9");
  EXPECT_EQ(cell("rmse"), "");  // image error: empty when the case was not scored
  CsvTable f = frames_table({r});
  EXPECT_EQ(f.header, (std::vector<std::string>{"case", "round", "frame", "ms", "cpu_ms", "t_s"}));
  EXPECT_EQ(f.rows.size(), 10u);
  EXPECT_EQ(f.rows[9], (std::vector<std::string>{"x", "2", "9", "10", "", ""}));  // CPU time, start: unknown here
  r.frames[9].cpu_ms = 19.5;
  r.frames[9].t_s = 0.25;
  EXPECT_EQ(frames_table({r}).rows[9], (std::vector<std::string>{"x", "2", "9", "10", "19.5", "0.25"}));
}

}  // namespace
}  // namespace shadebench
