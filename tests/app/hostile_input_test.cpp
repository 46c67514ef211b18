// Hostile input and careless use (issue 13's reproducers): every one is refused in one line with exit 2
// (or is a failed row), within seconds, leaving nothing where nothing is promised.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "harness/app/cli/run_options.h"
#include "harness/app/run_folder/run_folder.h"
#include "harness/app/sweep/plan.h"
#include "harness/core/atomic_file.h"
#include "harness/core/csv.h"
#include "harness/core/image.h"
#include "harness/core/image_io.h"
#include "harness/core/input_error.h"
#include "harness/core/metrics/image_metrics.h"
#include "scenes/obj_loader.h"
#include "scenes/scene_spec.h"
#include "tests/support/process.h"

namespace shadebench {
namespace {
namespace fs = std::filesystem;

const std::string kSmall = "--triangles 1e3 --lights 1 --size 64x36 --frames 3 --min-time 0 --rounds 1 --quiet --ref-cache none ";

void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

std::string input_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

#define EXPECT_CONTAINS(text, needle) EXPECT_NE(std::string(text).find(needle), std::string::npos) << (text)

// One line on stderr, exit 2.
void expect_one_line_refusal(const test::CommandResult& r, const std::string& needle) {
  EXPECT_EQ(r.exit_status, 2) << r.err;
  EXPECT_CONTAINS(r.err, needle);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(Hostile, ASceneNested100000DeepIsRefusedBeforeItIsParsed) {
  const std::string text =
      R"({"name":"s","generator":"spheres","params":{"x":)" + std::string(100000, '[') + std::string(100000, ']') + "}}";
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_CONTAINS(input_error([&] { parse_scene_spec(text, "deep.json", "."); }), "deep.json:1: JSON nested deeper than 64 levels");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
}

TEST(Hostile, ADegenerateMeshIsRefusedNamingTheRuleItBreaks) {
  const std::string d = test::temp_dir("degenerate");
  const std::string faces = "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  write(d + "/same.obj", "v 1 1 1\nv 1 1 1\nv 1 1 1\nv 1 1 1\n" + faces);
  write(d + "/origin.obj", "v 0 0 0\nv 0 0 0\nv 0 0 0\nv 0 0 0\n" + faces);
  write(d + "/tiny.obj", "v 0 0 0\nv 1e-30 0 0\nv 0 1e-30 0\nv 0 0 1e-30\n" + faces);
  write(d + "/flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\n" + faces);  // extent, but every face a line
  for (const char* name : {"same", "origin", "tiny"})
    EXPECT_CONTAINS(input_error([&] { load_obj(d + "/" + name + ".obj"); }), "bounding box diagonal is");
  EXPECT_CONTAINS(input_error([&] { load_obj(d + "/flat.obj"); }), "every face has zero area");
  // A folder holding someone's own results.csv is not a run's leftovers: refused, untouched.
  fs::create_directories(d + "/theirs");
  write(d + "/theirs/results.csv", "name,score\nalice,3\n");
  auto mine = test::run_shadebench("run " + kSmall + "--variants simple --out " + d + "/theirs");
  expect_one_line_refusal(mine, "is not empty and holds no run");
  EXPECT_EQ(test::read_file(d + "/theirs/results.csv"), "name,score\nalice,3\n");
  // Through the binary: Embree aborted here once; now exit 2 before anything is written.
  auto r = test::run_shadebench("run " + kSmall + "--scene " + d + "/same.obj --out " + d + "/run");
  expect_one_line_refusal(r, "same.obj: the mesh's bounding box diagonal is 0");
  EXPECT_FALSE(fs::exists(d + "/run"));
}

// Lightmap charts for hostile meshes (found in review): 12,000 copies of one face share each edge
// 12,000 times (40,000 once wrapped the adjacency's 32-bit count, which then wrote past its end);
// 20,000 unconnected triangles are 20,000 charts, more than an atlas packs. Both run: the first bakes,
// the second's lightmap is skipped in one line.
TEST(Hostile, RepeatedFacesAndTriangleSoupsDoNotBreakTheLightmap) {
  const std::string d = test::temp_dir("soup");
  {
    std::ofstream fan(d + "/fan.obj");
    fan << "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    for (int i = 0; i < 12000; ++i) fan << "f 1 2 3\n";
    std::ofstream soup(d + "/soup.obj");
    for (int i = 0; i < 20000; ++i) {
      const int x = i % 150, y = i / 150;
      soup << "v " << 2 * x << " " << 2 * y << " 0\nv " << 2 * x + 1 << " " << 2 * y << " 0\nv " << 2 * x << " " << 2 * y + 1 << " 0\n";
    }
    for (int i = 0; i < 20000; ++i) soup << "f " << 3 * i + 1 << " " << 3 * i + 2 << " " << 3 * i + 3 << "\n";
  }
  auto fan = test::run_shadebench("run --lights 1 --size 64x36 --variants lightmap --no-timing --quiet --ref-cache none --scene " + d +
                                  "/fan.obj --out " + d + "/fan");
  ASSERT_EQ(fan.exit_status, 0) << fan.err;
  EXPECT_EQ(read_run_folder(d + "/fan").cases.at(0).status, CaseStatus::Ok);
  auto soup = test::run_shadebench("run --lights 1 --size 64x36 --variants lightmap --no-timing --quiet --ref-cache none --scene " + d +
                                   "/soup.obj --out " + d + "/soup");
  ASSERT_EQ(soup.exit_status, 0) << soup.err;
  const CaseResult c = read_run_folder(d + "/soup").cases.at(0);
  EXPECT_EQ(c.status, CaseStatus::Skipped);
  EXPECT_CONTAINS(c.note, "20000 lightmap charts, more than the 16384 an atlas packs");
}

TEST(Hostile, NormalsOfAnyFiniteLengthBecomeUnitNormals) {
  // Found by fuzz_obj: `vn 0 0 5.5e24` squared overflows a float, and the normal became (0, 0, 0).
  const std::string d = test::temp_dir("normals");
  write(d + "/n.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 5.5e24\nvn 1e-30 0 0\nf 1//1 2//1 3//2\n");
  const Mesh m = load_obj(d + "/n.obj");
  ASSERT_EQ(m.normals.size(), 3u);
  EXPECT_EQ(m.normals[0], glm::vec3(0, 0, 1));
  EXPECT_EQ(m.normals[2], glm::vec3(1, 0, 0));
}

TEST(Hostile, FlipAtAnyPixelsPerDegreeStaysInsideItsRows) {
  ImageRgbaF a, b;
  a.width = b.width = 24, a.height = b.height = 16;
  a.pixels.assign(24 * 16 * 4, 0.25f), b.pixels.assign(24 * 16 * 4, 0.75f);
  for (double ppd : {500.0, 1000.0, 1e5}) {  // filter radii of 70 to 13,500 pixels on a 24-pixel row
    const double f = flip_ldr(a, b, ppd);
    EXPECT_TRUE(f >= 0 && f <= 1) << ppd << ": " << f;
  }
  const std::string d = test::temp_dir("diffppd");
  save_exr(a, d + "/a.exr");
  auto ok = test::run_shadebench("diff " + d + "/a.exr " + d + "/a.exr --ppd 500");
  EXPECT_EQ(ok.exit_status, 0) << ok.err;
  EXPECT_CONTAINS(ok.out, "flip_mean:   0 ");
  expect_one_line_refusal(test::run_shadebench("diff " + d + "/a.exr " + d + "/a.exr --ppd 1e5"), "--ppd: '1e5' is out of range [1, 1000]");
}

TEST(Hostile, FifosAndDevicesAreRefusedWithoutBlocking) {
  const std::string d = test::temp_dir("fifo");
  ASSERT_EQ(mkfifo((d + "/scene.json").c_str(), 0644), 0);
  ASSERT_EQ(mkfifo((d + "/mesh.obj").c_str(), 0644), 0);
  ASSERT_EQ(mkfifo((d + "/albedo.png").c_str(), 0644), 0);
  ASSERT_EQ(mkfifo((d + "/image.exr").c_str(), 0644), 0);
  EXPECT_CONTAINS(input_error([&] { load_scene_spec(d + "/scene.json"); }), "scene.json: the scene file is a FIFO, not a regular file");
  EXPECT_CONTAINS(input_error([&] { load_scene_spec("/dev/zero"); }), "/dev/zero: the scene file is a character device");
  EXPECT_CONTAINS(input_error([&] { load_scene_spec(d + "/mesh.obj"); }), "mesh.obj: the OBJ file is a FIFO");
  write(d + "/textured.json", R"({"generator":"spheres","params":{"sphere_material":{"albedo_texture":"albedo.png"}}})");
  EXPECT_CONTAINS(input_error([&] { load_scene_spec(d + "/textured.json"); }), "the albedo texture is a FIFO");
  expect_one_line_refusal(test::run_shadebench("diff " + d + "/image.exr " + d + "/image.exr"), "image.exr: the image is a FIFO");
  // A reference-cache entry that is a FIFO is a miss: the run renders the reference and goes on.
  const std::string cache = d + "/cache", out = d + "/run";
  auto first = test::run_shadebench("run " + kSmall + "--variants simple --no-timing --ref-cache " + cache + " --out " + out + "0");
  ASSERT_EQ(first.exit_status, 0) << first.err;
  size_t entries = 0;
  for (const auto& e : fs::directory_iterator(cache)) {
    fs::remove(e.path());
    ASSERT_EQ(mkfifo(e.path().c_str(), 0644), 0);
    ++entries;
  }
  ASSERT_EQ(entries, 1u);
  auto again = test::run_shadebench("run " + kSmall + "--variants simple --no-timing --ref-cache " + cache + " --out " + out, "timeout 60");
  EXPECT_EQ(again.exit_status, 0) << again.err;
}

TEST(Hostile, OptionsThatWouldNeverFinishAreRefusedAtOnce) {
  auto refused = [](std::vector<std::string> args) { return input_error([&] { parse_run_options(args); }); };
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_CONTAINS(refused({"--warmup", "1e9"}), "--warmup: 1000000000 is out of range [0, 1000]");
  EXPECT_CONTAINS(refused({"--rounds", "1e5"}), "--rounds: 100000 is out of range [1, 100]");
  EXPECT_CONTAINS(refused({"--frames", "1e9"}), "--frames: 1000000000 is out of range [1, 20000]");
  EXPECT_CONTAINS(refused({"--triangles", "2..1e15x1.000001"}), "the range gives 33845647 values, more than 1000");
  EXPECT_CONTAINS(refused({"--size", "16384x16384"}), "--size: '16384x16384': larger than 16384 a side or 33177600 pixels");
  EXPECT_CONTAINS(refused({"--max-time", "1e9"}), "--max-time: ");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
  // The frames a run would hold, counted by the plan before any work: 88 cases x 1000 processes x 20000 frames.
  SweepConfig c = parse_run_options(
      {"--triangles", "1e3", "--lights", "1..1024x2", "--size", "64x36,96x54", "--processes", "1000", "--frames", "20000"});
  EXPECT_CONTAINS(input_error([&] { plan_sweep(c); }),
                  "--frames: 20000 frames x 1000 processes x 88 cases would record more than 20000000");
}

// A PNG whose header declares width x height, with no pixel data behind it.
std::string png_header(uint32_t width, uint32_t height) {
  auto crc = [](const std::string& bytes) {
    uint32_t c = 0xffffffffu;
    for (unsigned char b : bytes) {
      c ^= b;
      for (int k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
    }
    return c ^ 0xffffffffu;
  };
  auto be = [](uint32_t v) { return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; };
  const std::string ihdr = "IHDR" + be(width) + be(height) + std::string{8, 2, 0, 0, 0};
  const std::string idat = std::string("IDAT") + std::string("\x78\x9c\x03\x00\x00\x00\x00\x01", 8);  // an empty zlib stream
  const std::string iend = "IEND";
  return std::string("\x89PNG\r\n\x1a\n", 8) + be(13) + ihdr + be(crc(ihdr)) + be(8) + idat + be(crc(idat)) + be(0) + iend + be(crc(iend));
}

TEST(Hostile, AnImageIsMeasuredByItsHeaderBeforeItIsDecoded) {
  const std::string d = test::temp_dir("bigpng");
  write(d + "/big.png", png_header(16384, 16384));
  ASSERT_LT(fs::file_size(d + "/big.png"), 100u);
  const auto t0 = std::chrono::steady_clock::now();
  expect_one_line_refusal(test::run_shadebench("diff " + d + "/big.png " + d + "/big.png"),
                          "big.png: the image is 16384x16384, more than diff compares");
  write(d + "/textured.json", R"({"generator":"spheres","params":{"sphere_material":{"albedo_texture":"big.png"}}})");
  EXPECT_CONTAINS(
      input_error([&] { load_scene_spec(d + "/textured.json"); }),
      "field 'params.sphere_material.albedo_texture': " + d + "/big.png: the albedo texture is 16384x16384, more than 4096 a side");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
}

TEST(Hostile, ASceneNameThatIsAPathIsRefused) {
  const std::string d = test::temp_dir("names");
  for (const std::string name : {"../../../../TRAVERSED", "/tmp/ABSOLUTE", ".hidden", "a b"}) {
    const std::string text = R"({"name":")" + name + R"(","generator":"spheres"})";
    EXPECT_CONTAINS(input_error([&] { parse_scene_spec(text, "n.json", d); }), "n.json: field 'name': '" + name + "'");
  }
  // An OBJ's file name is made plain instead: its case ids stay inside the run folder.
  write(d + "/my bunny.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(load_scene_spec(d + "/my bunny.obj").name, "my_bunny");
}

TEST(Hostile, TwoScenesOfOneNameAreRefused) {
  const std::string d = test::temp_dir("twonames");
  write(d + "/green.json", R"({"name":"spheres","generator":"spheres","params":{"sphere_material":{"diffuse":[0.1,0.9,0.1]}}})");
  expect_one_line_refusal(test::run_shadebench("run " + kSmall + "--scene spheres," + d + "/green.json --out " + d + "/run"),
                          "are both named 'spheres'");
  EXPECT_FALSE(fs::exists(d + "/run"));
}

pid_t spawn(const std::string& command) {
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

TEST(Hostile, ARunFolderIsOwnedByOneRunAtATime) {
  const std::string d = test::temp_dir("lock"), out = d + "/run";
  const pid_t first = spawn(std::string("exec ") + SHADEBENCH_BINARY + " run " + kSmall +
                            "--variants simple --min-time 1 --no-error --out " + out + " >" + d + "/first.txt 2>&1");
  for (int i = 0; i < 100 && !fs::exists(out + "/meta.json"); ++i) usleep(50000);
  ASSERT_TRUE(fs::exists(out + "/meta.json"));
  auto second = test::run_shadebench("run " + kSmall + "--variants simple --no-error --out " + out);
  expect_one_line_refusal(second, "'" + out + "' is in use by another shadebench run (pid " + std::to_string(first) + ")");
  auto resumed = test::run_shadebench("run " + kSmall + "--variants simple --min-time 3 --no-error --resume --out " + out);
  expect_one_line_refusal(resumed, "is in use by another shadebench run");
  int status = 0;
  waitpid(first, &status, 0);
  EXPECT_EQ(WEXITSTATUS(status), 0) << test::read_file(d + "/first.txt");
  EXPECT_EQ(read_run_folder(out).cases.size(), 1u);
}

TEST(Hostile, AFolderThatHoldsNoRunIsNeverReused) {
  const std::string d = test::temp_dir("unrelated");
  fs::create_directories(d + "/mine");
  write(d + "/mine/thesis.tex", "precious");
  expect_one_line_refusal(test::run_shadebench("run " + kSmall + "--variants simple --out " + d + "/mine"),
                          "is not empty and holds no run");
  EXPECT_EQ(test::read_file(d + "/mine/thesis.tex"), "precious");
  EXPECT_EQ(std::distance(fs::directory_iterator(d + "/mine"), fs::directory_iterator()), 1) << "nothing added";
}

TEST(Hostile, ARunInterruptedBeforeItsFirstRecordResumesAndLeavesNoTemporaries) {
  const std::string d = test::temp_dir("early"), out = d + "/run";
  // What a run interrupted during its start leaves: empty tables, an images folder with a writer's temporary.
  fs::create_directories(out + "/images");
  for (const char* t : {"results.csv", "frames.csv", "calibration.csv"}) write(out + "/" + t, "");
  write(out + "/images/.spheres-t1000-l1-simple-64x36.png.tmp-AbC123.png", "half");
  auto r = test::run_shadebench("run " + kSmall + "--variants simple --resume --out " + out);
  EXPECT_EQ(r.exit_status, 0) << r.err;
  EXPECT_CONTAINS(r.err, "was interrupted before its first record: starting it");
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_FALSE(is_temporary_name(e.path().filename().string())) << "left behind: " << e.path();
  EXPECT_EQ(read_run_folder(out).cases.size(), 1u);
}

TEST(Hostile, AFullDiskIsOneLineAndTheRunContinuesAfterwards) {
  const std::string d = test::temp_dir("full"), out = d + "/run";
  // 16 blocks a file (8 KiB under dash, 16 under bash): enough for the tables and meta.json, not for a 256x144 EXR.
  auto r = test::run_shadebench("run " + kSmall + "--size 256x144 --variants simple,pixel --out " + out, "ulimit -f 16;");
  EXPECT_EQ(r.exit_status, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_CONTAINS(r.err, "cannot write");
  EXPECT_CONTAINS(r.err, "--resume continues");
  auto resumed = test::run_shadebench("run " + kSmall + "--size 256x144 --variants simple,pixel --resume --out " + out);
  EXPECT_EQ(resumed.exit_status, 0) << resumed.err;
  EXPECT_EQ(read_run_folder(out).cases.size(), 2u);
}

TEST(Hostile, AWriteThroughAPlantedSymlinkReplacesTheLinkNotItsTarget) {
  const std::string d = test::temp_dir("symlink");
  write(d + "/victim", "precious");
  fs::create_symlink(d + "/victim", d + "/results.csv");
  write_file_atomic(d + "/results.csv", "case\n");
  EXPECT_EQ(test::read_file(d + "/victim"), "precious");
  EXPECT_FALSE(fs::is_symlink(d + "/results.csv"));
  EXPECT_EQ(test::read_file(d + "/results.csv"), "case\n");
  for (const auto& e : fs::directory_iterator(d)) EXPECT_FALSE(is_temporary_name(e.path().filename().string())) << e.path();
}

// A small real run (the shared one), and copies of it with one file damaged.
class BadRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(test::temp_dir("badrun"));
    fs::copy(test::shared_sweep_run(), *dir_ + "/good", fs::copy_options::recursive);
  }
  static void TearDownTestSuite() { delete dir_; }
  // A copy of the good run with `file` rewritten by `edit`; returns its folder.
  std::string damaged(const std::string& name, const std::string& file, const std::function<std::string(std::string)>& edit) {
    const std::string d = *dir_ + "/" + name;
    fs::create_directory(d);
    for (const char* f : {"meta.json", "results.csv", "frames.csv", "calibration.csv"}) fs::copy(*dir_ + "/good/" + f, d + "/" + f);
    write(d + "/" + file, edit(test::read_file(d + "/" + file)));
    return d;
  }
  // compare GOOD DAMAGED (and the other way round) is one line and exit 2, within seconds.
  void expect_refused(const std::string& d, const std::string& needle) {
    for (const std::string& order : {*dir_ + "/good " + d, d + " " + *dir_ + "/good"}) {
      auto r = test::run_shadebench("compare " + order, "timeout 20");
      expect_one_line_refusal(r, needle);
    }
    auto m = test::run_shadebench("merge " + d + "-merged " + d, "timeout 20");
    expect_one_line_refusal(m, needle);
    EXPECT_FALSE(fs::exists(d + "-merged"));
  }
  // The cell of data row `row` (1-based) in column `column`.
  static std::string set_cell(const std::string& csv, size_t row, const std::string& column, const std::string& value) {
    CsvTable t = parse_csv(csv, "test");
    t.rows.at(row - 1).at(static_cast<size_t>(t.column(column))) = value;
    return to_csv(t);
  }
  static std::string* dir_;
};
std::string* BadRun::dir_ = nullptr;

TEST_F(BadRun, AResultsTableWithoutCasesIsNothingToJudge) {
  const std::string d = damaged("headeronly", "results.csv", [](std::string t) { return t.substr(0, t.find('\n') + 1); });
  write(d + "/frames.csv", "case,process,round,frame,ms,cpu_ms,t_s\n");
  expect_refused(d, "results.csv: no cases");
}

TEST_F(BadRun, AGarbageCellNamesItsRowAndColumn) {
  expect_refused(damaged("status", "results.csv", [](std::string t) { return set_cell(t, 1, "status", "okay"); }),
                 "results.csv: row 2, column 'status': 'okay' is not a status");
  expect_refused(damaged("triangles", "results.csv", [](std::string t) { return set_cell(t, 2, "triangles", "many"); }),
                 "results.csv: row 3, column 'triangles': 'many' is not a number");
}

TEST_F(BadRun, FramesCutMidLineOrTimesThatAreNoTimesAreRefused) {
  expect_refused(damaged("cut", "frames.csv", [](std::string t) { return t.substr(0, t.size() - 3); }), "frames.csv: ends mid-line");
  expect_refused(damaged("negative", "frames.csv", [](std::string t) { return set_cell(t, 1, "ms", "-1.5"); }),
                 "frames.csv: row 2, column 'ms': '-1.5' is not a frame time");
  expect_refused(damaged("infinite", "frames.csv", [](std::string t) { return set_cell(t, 2, "ms", "inf"); }),
                 "frames.csv: row 3, column 'ms': 'inf' is not a frame time");
  expect_refused(damaged("cpu", "frames.csv", [](std::string t) { return set_cell(t, 2, "cpu_ms", "-inf"); }),
                 "column 'cpu_ms': '-inf' is not a CPU time");
  // NaN is what a lost GPU timer query records: in a wall-clock run it is no sample but a refusal.
  expect_refused(damaged("nan", "frames.csv", [](std::string t) { return set_cell(t, 1, "ms", "nan"); }),
                 "frames.csv: row 2, column 'ms': 'nan' is not a frame time");
}

TEST_F(BadRun, AMalformedMetaJsonNamesTheFieldNotTheLibrary) {
  expect_refused(damaged("truncated", "meta.json", [](std::string t) { return t.substr(0, t.size() / 2); }),
                 ": malformed JSON: parse error");
  expect_refused(damaged("processes", "meta.json",
                         [](std::string t) {
                           auto j = nlohmann::json::parse(t);
                           j["processes"] = "all of them";
                           return j.dump();
                         }),
                 "meta.json: field 'processes': \"all of them\" is not an array");
  expect_refused(damaged("index", "meta.json",
                         [](std::string t) {
                           auto j = nlohmann::json::parse(t);
                           j["processes"][0]["index"] = "one";
                           return j.dump();
                         }),
                 "meta.json: field 'processes[0].index': \"one\" is not a process number");
  expect_refused(damaged("renderer", "meta.json",
                         [](std::string t) {
                           auto j = nlohmann::json::parse(t);
                           j["gl"]["renderer"] = 7;
                           return j.dump();
                         }),
                 "meta.json: field 'gl.renderer': 7 is not a string");
}
}  // namespace
}  // namespace shadebench
