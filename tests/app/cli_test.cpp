// The command line as a user meets it through the binary: bad input is one line on stderr, exit 2 and
// nothing written (every other kind is checked in-process: tests/app/options_test.cpp); help and info.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "harness/core/image_io.h"
#include "tests/support/process.h"

namespace shadebench {
namespace {
namespace fs = std::filesystem;

const std::string kSmall = "--triangles 1e3 --lights 1 --size 64x36 --frames 3 --min-time 0 --rounds 1 --quiet --ref-cache none ";

void expect_refused(const std::string& args, const std::string& needle, const std::string& env = "") {
  const std::string out = test::temp_dir("refused") + "/run";
  auto r = test::run_shadebench(args + " --out " + out, env);
  EXPECT_EQ(r.exit_status, 2) << args << ": " << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << args << ": " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  EXPECT_FALSE(fs::exists(out)) << args << " wrote " << out;
}

TEST(Cli, BadInputIsOneLineExitTwoAndNothingWritten) {
  expect_refused("run " + kSmall + "--frmaes 3", "run: unknown option '--frmaes'");
  expect_refused("run " + kSmall + "--scene /nonexistent/scene.json", "/nonexistent/scene.json: cannot open");
  // Checked against the GL context, still before anything is written.
  expect_refused("run " + kSmall + "--size 20000x20000", "--size: '20000x20000': larger than 16384 a side");
  expect_refused("run " + kSmall + "--backend glfw", "xvfb-run", "env -u DISPLAY");
}

TEST(Cli, EveryCommandHasHelpAndAnUnknownOneIsRefused) {
  for (const char* c : {"info", "run", "ab", "compare", "merge", "check", "diff", "stress", "phong-match"}) {
    auto r = test::run_shadebench(std::string(c) + " --help");
    EXPECT_EQ(r.exit_status, 0) << c;
    EXPECT_NE(r.out.find("usage: shadebench " + std::string(c)), std::string::npos) << c << ": " << r.out;
  }
  auto r = test::run_shadebench("frobnicate");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("unknown command 'frobnicate'"), std::string::npos) << r.err;
}

// Every command takes --opt=value as --opt value, says its version and the commit it was built from
// (what meta.json records), and a bare `shadebench` is a usage error: the usage on stderr, exit 2.
TEST(Cli, OptionsTakeEitherSpellingAndEveryCommandSaysItsVersion) {
  const std::string out = test::temp_dir("equals") + "/run";
  auto r = test::run_shadebench(
      "run --triangles=1e3 --lights=1 --size=64x36 --variants=simple --frames=1 --min-time=0 --rounds=1 "
      "--quiet --ref-cache=none --out=" +
      out);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const std::string meta = test::read_file(out + "/meta.json");
  EXPECT_NE(meta.find("\"64x36\""), std::string::npos);
  auto version = test::run_shadebench("--version");
  ASSERT_EQ(version.exit_status, 0);
  const size_t at = version.out.find("(commit ");
  ASSERT_NE(at, std::string::npos) << version.out;
  const std::string commit = version.out.substr(at + 8, version.out.find_first_of(" ,", at + 8) - at - 8);
  // The source tree's HEAD when it was built (scripts/test.sh builds, then tests), by git itself.
  const test::CommandResult git = test::run_command("git -C " SHADEBENCH_SOURCE_DIR " rev-parse HEAD");
  EXPECT_EQ(commit, git.exit_status == 0 ? git.out.substr(0, git.out.find('\n')) : "unknown");
  EXPECT_NE(meta.find("\"commit\": \"" + commit + "\""), std::string::npos) << commit << " not in meta.json";
  for (const char* c : {"info", "run", "ab", "compare", "merge", "check", "diff", "stress", "phong-match"}) {
    auto v = test::run_shadebench(std::string(c) + " --version");
    EXPECT_EQ(v.exit_status, 0) << c << ": " << v.err;
    EXPECT_EQ(v.out, version.out) << c;
  }
  auto bare = test::run_shadebench("");
  EXPECT_EQ(bare.exit_status, 2);
  EXPECT_TRUE(bare.out.empty()) << bare.out;
  EXPECT_NE(bare.err.find("usage: shadebench COMMAND"), std::string::npos) << bare.err;
}

// A process pinned to one CPU sizes its pools by it (tests/core/cpu_affinity_test.cpp checks the pool).
TEST(Cli, InfoCountsTheCpusThisProcessMayUse) {
  auto r = test::run_shadebench("info", "taskset -c 0");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("CPUs this process may use: 0 (1 worker thread for"), std::string::npos) << r.out;
}

// The matched Phong exponents as docs/design.md states them (tests/core/phong_match_test.cpp checks them
// against an independent implementation); bad values exit 2.
TEST(Cli, PhongMatchPrintsTheExponentsTheDocsState) {
  auto r = test::run_shadebench("phong-match 16 32");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("        16      3.89518   0.2434"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("        32      8.13794   0.2543         0.6520         0.0641"), std::string::npos) << r.out;
  auto bad = test::run_shadebench("phong-match 2e4");
  EXPECT_EQ(bad.exit_status, 2);
  EXPECT_NE(bad.err.find("phong-match: '2e4' is outside [0, 1e4]"), std::string::npos) << bad.err;
}

TEST(Cli, DiffScoresTwoImageFilesAsTheSweepDoes) {
  // The fixture pair's RMSE by numpy and FLIP by NVlabs' FLIP.h (tests/fixtures/metrics/expected.json).
  const std::string dir = SHADEBENCH_FIXTURES_DIR "/metrics/";
  auto r = test::run_shadebench("diff " + dir + "gradient-noise.ref.exr " + dir + "gradient-noise.test.exr");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("size:        96x64"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("rmse:        0.01991578"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("flip_mean:   0.0489"), std::string::npos) << r.out;
  const std::string small = test::temp_dir("diff") + "/small.png";
  save_png_rgb8(2, 2, std::vector<unsigned char>(12, 7), "test", small);
  auto sizes = test::run_shadebench("diff " + dir + "gradient-noise.ref.exr " + small);
  EXPECT_EQ(sizes.exit_status, 2);
  auto missing = test::run_shadebench("diff " + dir + "gradient-noise.ref.exr /nonexistent.exr");
  EXPECT_EQ(missing.exit_status, 2);
  EXPECT_NE(missing.err.find("/nonexistent.exr: no such file"), std::string::npos) << missing.err;
}

TEST(Cli, InfoNamesTheRendererAndTheClock) {
  auto r = test::run_shadebench("info");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  for (const char* needle : {"(GL 4.5 core)", "renderer:", "GLSL version:", "max texture size:", "frame clock (--clock auto): wall"})
    EXPECT_NE(r.out.find(needle), std::string::npos) << needle << ": " << r.out;
}

}  // namespace
}  // namespace shadebench
