// Scenes anyone can reproduce, and the stress suite, through the shadebench binary on llvmpipe.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "harness/app/run_folder/run_folder.h"
#include "harness/core/csv.h"
#include "tests/support/process.h"

namespace shadebench {
namespace {
namespace fs = std::filesystem;

// A run's resolved scene file, given back to `run --scene`, renders its case again to the same
// interior PSNR: the seeded spheres (lights laid out and scaled by 1/N) and an OBJ mesh (by path and hash).
TEST(ResolvedScene, ReRendersItsCaseToTheSameInteriorPsnr) {
  const std::string dir = test::temp_dir("resolved");
  for (const std::string scene : {"spheres --triangles 3000 --lights 3", "bunny --lights 2"}) {
    const std::string first = dir + "/first-" + scene.substr(0, 5), again = dir + "/again-" + scene.substr(0, 5);
    auto r =
        test::run_shadebench("run --scene " + scene + " --variants pixel --size 96x64 --no-timing --quiet --ref-cache none --out " + first);
    ASSERT_EQ(r.exit_status, 0) << r.err;
    const RunFolder a = read_run_folder(first);
    ASSERT_EQ(a.cases.size(), 1u);
    ASSERT_FALSE(a.cases[0].scene_file.empty());
    const std::string file = first + "/" + a.cases[0].scene_file;
    ASSERT_TRUE(fs::exists(file)) << file;
    const std::string text = test::read_file(file);
    EXPECT_NE(text.find("\"list\""), std::string::npos);       // every light, explicitly
    EXPECT_NE(text.find("\"materials\""), std::string::npos);  // every object's material
    if (scene.rfind("bunny", 0) == 0) {
      EXPECT_NE(text.find("\"file_hash\": \"fnv1a64:"), std::string::npos);
    }
    r = test::run_shadebench("run --scene " + file + " --variants pixel --size 96x64 --no-timing --quiet --ref-cache none --out " + again);
    ASSERT_EQ(r.exit_status, 0) << r.err;
    const RunFolder b = read_run_folder(again);
    ASSERT_EQ(b.cases.size(), 1u);
    EXPECT_EQ(b.cases[0].triangles, a.cases[0].triangles);
    EXPECT_EQ(b.cases[0].lights, a.cases[0].lights);
    ASSERT_TRUE(a.cases[0].error && b.cases[0].error);
    EXPECT_DOUBLE_EQ(b.cases[0].error->interior_psnr_db, a.cases[0].error->interior_psnr_db) << scene;
  }
}

TEST(ResolvedScene, AChangedMeshIsRefused) {
  const std::string dir = test::temp_dir("resolved-hash");
  std::ofstream(dir + "/m.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  auto r = test::run_shadebench("run --scene " + dir + "/m.obj --variants pixel --size 32x32 --no-timing --quiet --ref-cache none --out " +
                                dir + "/run");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const RunFolder run = read_run_folder(dir + "/run");
  std::ofstream(dir + "/m.obj", std::ios::app) << "v 0 0 1\n";
  r = test::run_shadebench("run --scene " + dir + "/run/" + run.cases[0].scene_file + " --no-timing --out " + dir + "/again");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("field 'params.file_hash'"), std::string::npos) << r.err;
}

std::map<std::string, std::map<std::string, std::string>> rows_by_case(const CsvTable& t) {
  std::map<std::string, std::map<std::string, std::string>> out;
  for (const auto& row : t.rows) {
    std::map<std::string, std::string> cells;
    for (size_t i = 0; i < t.header.size(); ++i) cells[t.header[i]] = row[i];
    out[cells["setting"] + "/" + cells["variant"]] = cells;
  }
  return out;
}

// The trap settings render no NaN or Inf in any variant and stay within their bounds; the world-space
// path's error at 1e7 is far beyond both its bound and the camera-relative error.
TEST(Stress, TrapsStayFiniteAndWithinBoundsAndCameraRelativePositionsMatter) {
  const std::string out = test::temp_dir("stress") + "/run";
  auto r = test::run_shadebench(
      "stress --raster float --triangles 4000 --out " + out +
      " --only light-on-ground-k1,l-opposite-e-tilted,zero-normals,opposing-normals,shininess-1e4,k2-1e30,offset-1e7,offset-1e7-world");
  ASSERT_EQ(r.exit_status, 0) << r.out << r.err;
  const CsvTable t = parse_csv(test::read_file(out + "/stress.csv"), "stress.csv");
  const auto rows = rows_by_case(t);
  ASSERT_EQ(rows.size(), 8u * 5u);  // every setting through every registered variant
  for (const auto& [id, c] : rows) {
    const bool baked = c.at("variant") == "lightmap" || c.at("variant") == "lightmap-spec";
    if (c.at("status") == "skipped") {  // a mesh without charts: nothing to bake
      EXPECT_TRUE(baked) << id;
      EXPECT_NE(c.at("note").find("no lightmap chart"), std::string::npos) << id;
      continue;
    }
    EXPECT_EQ(c.at("nan_pixels"), "0") << id;
    EXPECT_EQ(c.at("inf_pixels"), "0") << id;
    EXPECT_EQ(c.at("reference_non_finite"), "0") << id;
    EXPECT_GT(std::stoul(c.at("scored_pixels")), 1000u) << id;
    if (baked) {
      EXPECT_EQ(c.at("status"), "census") << id;
    } else if (c.at("camera_relative") == "1") {
      EXPECT_EQ(c.at("status"), "pass") << id;
      EXPECT_LE(std::stod(c.at("ratio")), 1.0) << id;
    }
    EXPECT_TRUE(fs::exists(out + "/" + c.at("scene_file"))) << id;
  }
  for (const char* v : {"simple", "vertex", "pixel"}) {
    const double with = std::stod(rows.at(std::string("offset-1e7/") + v).at("rel_error"));
    const double without = std::stod(rows.at(std::string("offset-1e7-world/") + v).at("rel_error"));
    EXPECT_GE(without, 10.0 * with) << v;
    EXPECT_GT(std::stod(rows.at(std::string("offset-1e7-world/") + v).at("ratio")), 1.0) << v;  // the bound sees it
  }
  // Every setting is a scene file that run accepts.
  r = test::run_shadebench("run --scene " + out +
                           "/scenes/zero-normals.json --variants pixel --size 64x64 --no-timing --quiet "
                           "--ref-cache none --out " +
                           out + "-rerun");
  EXPECT_EQ(r.exit_status, 0) << r.err;
}

// The approximations' own shader code (the lecture's pair, the interpolated distance, the matched
// exponents' material block) through the traps that reach it: a census, every pixel finite; the lecture
// and the interpolated distance skip 1024 lights in one line (their varyings).
TEST(Stress, TheApproximationsStayFiniteThroughTheTraps) {
  const std::string out = test::temp_dir("stress-approx") + "/run";
  auto r = test::run_shadebench(
      "stress --variants lecture,pixel-interpolated-distance,pixel-phong-matched,vertex-phong-matched --size 64 "
      "--triangles 4000 --out " +
      out +
      " --only light-on-ground-k1,light-within-dmin,l-opposite-e-directional,"
      "directional,opposing-normals,zero-normals,shininess-1e4,lights-1024");
  ASSERT_EQ(r.exit_status, 0) << r.out << r.err;
  const auto rows = rows_by_case(parse_csv(test::read_file(out + "/stress.csv"), "stress.csv"));
  ASSERT_EQ(rows.size(), 8u * 4u);
  for (const auto& [id, c] : rows) {
    if (c.at("status") == "skipped") {
      EXPECT_EQ(c.at("setting"), "lights-1024") << id;
      EXPECT_NE(c.at("note").find("GL_MAX_VARYING_VECTORS"), std::string::npos) << id;
      continue;
    }
    EXPECT_EQ(c.at("status"), "census") << id;
    EXPECT_EQ(c.at("nan_pixels"), "0") << id;
    EXPECT_EQ(c.at("inf_pixels"), "0") << id;
  }
  EXPECT_EQ(rows.at("lights-1024/lecture").at("status"), "skipped");
  EXPECT_EQ(rows.at("lights-1024/pixel-phong-matched").at("status"), "census");
}

// The sweep's switches of this suite: --guards all compiles every guard and renders the ordinary scene
// to the same error (the guards change nothing where their traps are not reached); --no-camera-relative
// renders a scene at the origin alike (within float rounding); both are recorded.
TEST(Stress, GuardsAndCameraRelativeSwitchesThroughTheSweep) {
  const std::string dir = test::temp_dir("switches");
  const std::string base =
      "run --scene spheres --triangles 3000 --lights 2 --variants pixel,vertex --size 96x54 --no-timing --quiet --ref-cache none";
  std::map<std::string, RunFolder> runs;
  for (const std::string mode : {"auto", "all", "world"}) {
    const std::string extra = mode == "all" ? " --guards all" : mode == "world" ? " --no-camera-relative" : "";
    auto r = test::run_shadebench(base + extra + " --out " + dir + "/" + mode);
    ASSERT_EQ(r.exit_status, 0) << r.err;
    runs.emplace(mode, read_run_folder(dir + "/" + mode));
  }
  EXPECT_EQ(runs.at("all").meta["config"]["guards"], "all");
  EXPECT_EQ(runs.at("world").meta["config"]["camera_relative"], false);
  for (size_t i = 0; i < 2; ++i) {
    const CaseResult &a = runs.at("auto").cases[i], &g = runs.at("all").cases[i], &w = runs.at("world").cases[i];
    EXPECT_EQ(a.guards, "") << a.id;  // the seeded lights sit far from every surface, the normals are unit
    EXPECT_EQ(g.guards, "min-light-distance;vanishing-normals") << g.id;
    ASSERT_TRUE(a.error && g.error && w.error);
    EXPECT_NEAR(g.error->interior_psnr_db, a.error->interior_psnr_db, 1e-9) << g.id;
    EXPECT_NEAR(w.error->interior_psnr_db, a.error->interior_psnr_db, 0.5) << w.id;
  }
}

// The rasteriser allowance is a recorded switch: snapped allows half a sub-pixel step (GL_SUBPIXEL_BITS),
// float 4 ULP of the window coordinates, so snapped's sample-position term is the larger; --list names
// every setting.
TEST(Stress, RasterAllowanceIsARecordedSwitch) {
  const std::string dir = test::temp_dir("stress-raster");
  std::map<std::string, double> sampling;
  for (const std::string raster : {"float", "snapped"}) {
    auto r = test::run_shadebench("stress --only ordinary --variants pixel --triangles 4000 --raster " + raster + " --out " + dir + "/" +
                                  raster);
    ASSERT_EQ(r.exit_status, 0) << r.out << r.err;
    const auto rows = rows_by_case(parse_csv(test::read_file(dir + "/" + raster + "/stress.csv"), "stress.csv"));
    EXPECT_EQ(rows.at("ordinary/pixel").at("status"), "pass");
    sampling[raster] = std::stod(rows.at("ordinary/pixel").at("rel_sampling"));
    const nlohmann::json meta = nlohmann::json::parse(test::read_file(dir + "/" + raster + "/meta.json"));
    EXPECT_EQ(meta["precision"]["raster"], raster);
  }
  EXPECT_GT(sampling["snapped"], 4.0 * sampling["float"]);
  auto r = test::run_shadebench("stress --list");
  ASSERT_EQ(r.exit_status, 0);
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 45);  // 42 settings and 3 world-space twins
  EXPECT_NE(r.out.find("l-opposite-e-tilted\tL = -E"), std::string::npos);
}

TEST(Stress, BadOptionsAreOneLineAndExit2) {
  for (const auto& [args, expect] :
       std::vector<std::pair<std::string, std::string>>{{"--only nosuch", "--only: unknown setting 'nosuch'"},
                                                        {"--raster fuzzy", "--raster: unknown rasteriser allowance 'fuzzy'"},
                                                        {"--size 8", "--size: 8 is out of range [16, 4096]"},
                                                        {"--variants phong", "--variants: unknown variant 'phong'"}}) {
    auto r = test::run_shadebench("stress " + args + " --out " + test::temp_dir("stress-bad") + "/x");
    EXPECT_EQ(r.exit_status, 2) << args;
    EXPECT_NE(r.err.find(expect), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
}  // namespace shadebench
