// The command line as a user meets it: every kind of bad input gives one line naming what is wrong,
// exit status 2 and no output; a small sweep writes a complete run folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "harness/core/csv.h"
#include "harness/app/run_folder/results.h"
#include "tests/test_support.h"

namespace shadebench {
namespace {
namespace fs = std::filesystem;

// A small, fast sweep (the options every run below shares).
const std::string kSmall = "--triangles 1e3 --lights 1 --size 64x36 --frames 3 --min-time 0 --rounds 1 --quiet --ref-cache none ";

struct BadInput {
  const char* name;
  std::string args;     // after "run", before --out
  std::string file;     // scene file contents ("" = none)
  std::string expect;   // a piece of the one-line message
};

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, OneLineExitTwoNoOutput) {
  const BadInput& b = GetParam();
  std::string dir = test::temp_dir(std::string("bad-") + b.name);
  std::string args = b.args;
  if (!b.file.empty()) {
    std::ofstream(dir + "/scene.json") << b.file;
    args += " --scene " + dir + "/scene.json";
  }
  std::string out = dir + "/run";
  auto r = test::run_shadebench("run " + kSmall + args + " --out " + out);
  EXPECT_EQ(r.exit_status, 2) << r.err;
  EXPECT_NE(r.err.find(b.expect), std::string::npos) << "stderr: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "stderr: " << r.err;
  EXPECT_FALSE(fs::exists(out)) << "bad input wrote " << out;
}

const char* kGoodLights = R"("lights": {"count": 1, "attenuation": [1, 0.1, 0.01]})";

INSTANTIATE_TEST_SUITE_P(
    Cli, BadInputTest,
    ::testing::Values(
        BadInput{"missing_scene", "--scene /nonexistent/scene.json", "", "/nonexistent/scene.json: cannot open"},
        BadInput{"malformed_json", "", "{\n  \"generator\": \"spheres\",\n  \"lights\": {,\n}", "scene.json:3: malformed JSON"},
        BadInput{"unknown_generator", "", R"({"generator": "teapot"})", "field 'generator': unknown generator 'teapot'"},
        BadInput{"unknown_field", "", R"({"generator": "spheres", "shinyness": 3})", "field 'shinyness': unknown field"},
        BadInput{"zero_attenuation", "", R"({"generator": "spheres", "lights": {"attenuation": [0, 0, 0]}})",
                 "field 'lights.attenuation': k0 = k1 = k2 = 0"},
        BadInput{"non_finite", "", "{\"generator\": \"spheres\",\n \"global_ambient\": [0.1, 1e999, 0.1]}",
                 "scene.json:2: number '1e999' is not finite"},
        BadInput{"shininess_range", "",
                 R"({"generator": "spheres", "params": {"sphere_material": {"shininess": 200}}})",
                 "field 'params.sphere_material.shininess': value 200 is out of range [0, 128]"},
        BadInput{"negative_colour", "", R"({"generator": "spheres", "global_ambient": -1})",
                 "field 'global_ambient': value -1 is out of range"},
        BadInput{"unknown_scene", "--scene nosuchscene", "", "--scene: unknown scene 'nosuchscene'"},
        BadInput{"missing_obj", "--scene /nonexistent/mesh.obj", "", "/nonexistent/mesh.obj: no such file"},
        BadInput{"unknown_variant", "--variants pixel,phong", "", "--variants: unknown variant 'phong'"},
        BadInput{"unknown_backend", "--backend vulkan", "", "--backend: unknown backend 'vulkan'"},
        BadInput{"unknown_preset", "--preset huge", "", "--preset: unknown preset 'huge'"},
        BadInput{"unknown_option", "--frmaes 3", "", "unknown option '--frmaes'"},
        BadInput{"negative_count", "--lights -1", "", "--lights: '-1': must not be negative"},
        BadInput{"non_numeric", "--triangles lots", "", "--triangles: 'lots': not a number"},
        BadInput{"too_many_lights", "--lights 1025", "", "--lights: 1025 is out of range [1, 1024]"},
        BadInput{"size_zero", "--size 0x0", "", "--size: '0x0': width and height must be at least 1"},
        BadInput{"size_too_large", "--size 20000x20000", "", "--size: 20000x20000 exceeds this context's maximum"},
        BadInput{"cpus_unknown", "--cpus 4095", "", "--cpus: '4095': CPU 4095 is not one this process may run on"},
        BadInput{"cpus_malformed", "--cpus 0,x", "", "--cpus: '0,x': 'x' is not a CPU number"},
        BadInput{"cpus_backwards", "--cpus 1-0", "", "--cpus: '1-0': the range '1-0' runs backwards"},
        BadInput{"memory", "--triangles 1e11", "", "GiB of memory is available"},
        BadInput{"glfw_without_display", "--backend glfw", "", "xvfb-run"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Cli, GlfwWithoutDisplayIsExitTwo) {
  auto r = test::run_shadebench("run " + kSmall + "--backend glfw --out " + test::temp_dir("glfw") + "/run", "env -u DISPLAY");
  EXPECT_EQ(r.exit_status, 2);
}

TEST(Cli, SmallSweepWritesACompleteRunFolder) {
  std::string out = test::temp_dir("sweep") + "/run";
  auto r = test::run_shadebench("run " + kSmall + "--variants simple,pixel,lightmap --out " + out);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("run folder: "), std::string::npos);
  CsvTable results = parse_csv(test::read_file(out + "/results.csv"), "results.csv");
  EXPECT_EQ(results.header, results_columns());
  ASSERT_EQ(results.rows.size(), 6u);  // the three calibrations + 3 cases
  EXPECT_EQ(results.rows[0][results.column("variant")], "calibration");
  // The dense calibration: 4R(R-1) triangles for R = 158, indexed, measured in the one round.
  EXPECT_EQ(results.rows[1][results.column("case")], "calibration-dense");
  EXPECT_EQ(results.rows[1][results.column("variant")], "calibration");
  EXPECT_EQ(results.rows[1][results.column("triangles")], "99224");
  EXPECT_EQ(results.rows[1][results.column("draw_path")], "elements");
  EXPECT_EQ(results.rows[1][results.column("frames")], "5");
  EXPECT_EQ(results.rows[1][results.column("rounds_measured")], "1");
  // The texture calibration, as there is a lightmapped case: 9 spheres of 4R(R-1) = 80 triangles (R = 5)
  // and 2 x 12^2 ground triangles, indexed, 3 frames before the lightmap's round, with its texture.
  EXPECT_EQ(results.rows[2][results.column("case")], "calibration-texture");
  EXPECT_EQ(results.rows[2][results.column("variant")], "calibration");
  EXPECT_EQ(results.rows[2][results.column("triangles")], "1008");
  EXPECT_EQ(results.rows[2][results.column("draw_path")], "elements");
  EXPECT_EQ(results.rows[2][results.column("frames")], "3");
  EXPECT_EQ(results.rows[2][results.column("texture_bytes")], "5242880");  // 256 x 256 x 10 texels of 8 bytes
  size_t frames_total = 0;
  for (const auto& row : results.rows) {
    EXPECT_EQ(row[results.column("status")], "ok") << row[results.column("note")];
    EXPECT_EQ(row[results.column("clock")], "wall");  // llvmpipe: timer queries miss rasterisation
    EXPECT_GE(std::stoul(row[results.column("frames")]), 3u);
    frames_total += std::stoul(row[results.column("frames")]);
  }
  auto cell = [&](int row, const char* col) { return results.rows[row][results.column(col)]; };
  EXPECT_EQ(cell(3, "case"), "spheres-t1000-l1-simple-64x36");
  EXPECT_EQ(cell(3, "triangles"), "1008");
  EXPECT_NE(cell(3, "rmse"), "");            // scored against the reference
  EXPECT_GT(std::stod(cell(4, "interior_psnr_db")), std::stod(cell(3, "interior_psnr_db")));  // pixel beats simple
  EXPECT_EQ(cell(3, "ref_spp"), "1");
  EXPECT_EQ(cell(3, "nan_pixels"), "0");
  EXPECT_GT(std::stod(cell(3, "coverage")), 0.3);
  EXPECT_NE(cell(5, "bake_ms"), "");        // the lightmap bakes
  EXPECT_NE(cell(5, "texture_bytes"), "0");
  EXPECT_EQ(cell(3, "bake_ms"), "");        // the others do not
  CsvTable frames = parse_csv(test::read_file(out + "/frames.csv"), "frames.csv");
  EXPECT_EQ(frames.rows.size(), frames_total);
  // Every frame has its process CPU time and its start since the first timed round; a calibration
  // burst precedes each case's frames in every round (the dense one opens the round), so the run's
  // first frame is a calibration one.
  double first_start = 1e9, first_calibration = 1e9;
  for (const auto& row : frames.rows) {
    const double cpu = std::stod(row[frames.column("cpu_ms")]), start = std::stod(row[frames.column("t_s")]);
    EXPECT_GT(cpu, 0.0);
    EXPECT_GE(start, 0.0);
    first_start = std::min(first_start, start);
    if (row[0] == "calibration" || row[0] == "calibration-dense") first_calibration = std::min(first_calibration, start);
  }
  EXPECT_LT(first_start, 0.5);  // counted from the first timed round, not from the set-up before it
  EXPECT_DOUBLE_EQ(first_calibration, first_start);
  auto meta = nlohmann::json::parse(test::read_file(out + "/meta.json"));
  for (const char* key : {"date", "host", "cpu", "gl", "mesa_version", "environment", "git", "build", "command_line", "config"})
    EXPECT_TRUE(meta.contains(key)) << key;
  EXPECT_EQ(meta["config"]["clock_resolved"], "wall");
  for (const char* v : {"simple", "pixel", "lightmap"})
    for (const char* ext : {".png", ".exr", ".ids.exr", ".ref.png", ".ref.exr", ".ref.ids.exr", ".heat.png"})
      EXPECT_TRUE(fs::exists(out + "/images/spheres-t1000-l1-" + std::string(v) + "-64x36" + ext)) << v << ext;
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "left behind: " << e.path();
  // compare divides the lightmap by the texture calibration (t after its weight), the others not.
  auto self = test::run_shadebench("compare " + out + " " + out);
  EXPECT_NE(self.exit_status, 2) << self.err;
  EXPECT_NE(self.out.find("calibration-texture (ratio 1.000) in the calibration's place"), std::string::npos) << self.out;
  EXPECT_NE(self.out.find("spheres-t1000-l1-lightmap-64x36              0.00t"), std::string::npos) << self.out;
  EXPECT_NE(self.out.find("spheres-t1000-l1-pixel-64x36                  0.00 "), std::string::npos) << self.out;
}

TEST(Cli, GpuClockRunsTimerQueriesEvenOnLlvmpipe) {
  std::string out = test::temp_dir("gpuclock") + "/run";
  auto r = test::run_shadebench("run " + kSmall + "--variants pixel --clock gpu --no-error --out " + out);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  CsvTable results = parse_csv(test::read_file(out + "/results.csv"), "results.csv");
  ASSERT_EQ(results.rows.size(), 3u);
  for (const auto& row : results.rows) {
    EXPECT_EQ(row[results.column("clock")], "gpu");
    ASSERT_NE(row[results.column("gpu_ms_median")], "");
    EXPECT_GE(std::stod(row[results.column("gpu_ms_median")]), 0.0);
  }
  CsvTable frames = parse_csv(test::read_file(out + "/frames.csv"), "frames.csv");
  EXPECT_GE(frames.rows.size(), 11u);  // 3 frames each for calibration and the case, 5 for the dense one
}

TEST(Cli, OsMesaBackendRunsTheSameSweep) {
  std::string out = test::temp_dir("osmesa") + "/run";
  auto r = test::run_shadebench("run " + kSmall + "--variants vertex --backend osmesa --out " + out);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  CsvTable results = parse_csv(test::read_file(out + "/results.csv"), "results.csv");
  EXPECT_EQ(results.rows[2][results.column("backend")], "osmesa");
  EXPECT_EQ(results.rows[2][results.column("status")], "ok");
}

TEST(Cli, InfoNamesTheClock) {
  auto r = test::run_shadebench("info");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  for (const char* needle : {"renderer:", "GLSL version:", "max texture size:", "max SSBO block size:", "frame clock"})
    EXPECT_NE(r.out.find(needle), std::string::npos) << needle;
}

TEST(Cli, MeshSceneWithoutChartsSkipsTheLightmap) {
  std::string dir = test::temp_dir("meshskip");
  std::ofstream(dir + "/tet.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  auto r = test::run_shadebench("run --lights 1 --size 64x36 --frames 3 --min-time 0 --rounds 1 --quiet --variants pixel,lightmap --scene " +
                                dir + "/tet.obj --out " + dir + "/run");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  CsvTable results = parse_csv(test::read_file(dir + "/run/results.csv"), "results.csv");
  ASSERT_EQ(results.rows.size(), 4u);
  EXPECT_EQ(results.rows[2][results.column("triangles")], "4");
  EXPECT_EQ(results.rows[2][results.column("status")], "ok");
  EXPECT_EQ(results.rows[3][results.column("status")], "skipped");
  EXPECT_NE(results.rows[3][results.column("note")].find("no lightmap chart"), std::string::npos);
}

}  // namespace
}  // namespace shadebench
