// The whole pipeline as a user runs it (the shadebench binary on llvmpipe): the variants converge
// towards the reference as the lecture says they should, the mesh reference agrees with GL, and a pinned
// run runs where it says. Accuracy is deterministic, unlike time.
#include <gtest/gtest.h>

#include <sched.h>

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "harness/app/run_folder/run_folder.h"
#include "tests/support/process.h"

namespace shadebench {
namespace {

TEST(Reference, PixelVariantOnTheBunnyMatchesTheMeshReference) {
  std::string out = test::temp_dir("bunnyref") + "/run";
  auto r = test::run_shadebench(
      "run --scene bunny --variants pixel --lights 2 --size 200x150 --no-timing --quiet "
      "--ref-cache none --out " +
      out);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const RunFolder run = read_run_folder(out);
  ASSERT_EQ(run.cases.size(), 1u);
  // The reference casts the very mesh GL draws, with the same interpolated normals: float arithmetic
  // and the exact local viewer remain.
  ASSERT_TRUE(run.cases[0].error.has_value());
  EXPECT_GT(run.cases[0].error->interior_psnr_db, 70.0);
  EXPECT_EQ(run.cases[0].nan_pixels, 0u);
}

// The accuracy targets on the pinned spheres scene, 8 lights, through the whole pipeline (at 320x180: the
// error is the tessellation's, and the same within 1.3 dB at 640x360).
class Convergence : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string out = test::temp_dir("convergence") + "/run";
    auto r = test::run_shadebench(
        "run --variants simple,vertex,pixel --triangles 1e4,4e4,1.6e5,6.4e5,1e6 --lights 8 --size 320x180 "
        "--no-timing --quiet --ref-cache none --out " +
        out);
    ASSERT_EQ(r.exit_status, 0) << r.err;
    run_ = new RunFolder(read_run_folder(out));
  }
  static void TearDownTestSuite() { delete run_; }
  static double psnr(const std::string& variant, size_t requested) {
    for (const auto& c : run_->cases)
      if (c.variant == variant && c.requested_triangles == requested && c.error) return c.error->interior_psnr_db;
    ADD_FAILURE() << "no row for " << variant << " " << requested;
    return NAN;
  }
  static size_t triangles(size_t requested) {
    for (const auto& c : run_->cases)
      if (c.requested_triangles == requested) return c.triangles;
    return 0;
  }
  // Least-squares slope of interior PSNR against log4(triangles) over 1e4 .. 6.4e5.
  static double slope(const std::string& variant) {
    const size_t counts[] = {10000, 40000, 160000, 640000};
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (size_t t : counts) {
      double x = std::log(static_cast<double>(triangles(t))) / std::log(4.0), y = psnr(variant, t);
      sx += x, sy += y, sxx += x * x, sxy += x * y;
    }
    return (4 * sxy - sx * sy) / (4 * sxx - sx * sx);
  }
  static RunFolder* run_;
};
RunFolder* Convergence::run_ = nullptr;

const size_t kCounts[] = {10000, 40000, 160000, 640000, 1000000};

// One test (one sweep of 15 cases up to a million triangles): CTest runs each test in a process of its own.
TEST_F(Convergence, TheVariantsConvergeAsTheLectureSays) {
  EXPECT_GE(psnr("pixel", 1000000), 80.0) << "pixel reaches 80 dB at a million triangles";
  for (const char* v : {"vertex", "pixel"}) {  // interpolation converges at second order: 12 dB per 4x
    const double s = slope(v);
    EXPECT_GE(s, 9.0) << v;
    EXPECT_LE(s, 15.0) << v;
  }
  for (size_t t : kCounts) {
    EXPECT_LE(psnr("vertex", t), psnr("pixel", t) - 10.0) << "vertex stays 10 dB below pixel at " << t;
    EXPECT_LE(psnr("simple", t), psnr("vertex", t) - 10.0) << "simple lacks the specular at " << t;
  }
  EXPECT_LT(psnr("simple", 640000) - psnr("simple", 160000), 3.0) << "which no tessellation brings back";
}

TEST(CpuAffinity, APinnedRunRunsOnThatCpuAndRecordsIt) {
  // The last CPU this test may run on, read here with the system call itself.
  cpu_set_t set;
  CPU_ZERO(&set);
  ASSERT_EQ(sched_getaffinity(0, sizeof set, &set), 0);
  int last = -1;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &set)) last = c;
  ASSERT_GE(last, 0);
  const std::string out = test::temp_dir("cpus") + "/run";
  auto r = test::run_shadebench(
      "run --triangles 1e3 --lights 1 --size 64x36 --variants simple --frames 3 --min-time 0 "
      "--rounds 1 --quiet --no-error --cpus last --out " +
      out);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  auto meta = nlohmann::json::parse(test::read_file(out + "/meta.json"));
  EXPECT_EQ(meta["cpu"]["affinity"], std::to_string(last));  // read after pinning, in the run itself
  EXPECT_EQ(meta["config"]["cpus"], "last");
}

}  // namespace
}  // namespace shadebench
