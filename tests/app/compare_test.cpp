// compare on run folders built here, whose numbers are known: the verdicts, the designs (paired under
// ab, independent otherwise), the calibration as a diagnostic, the quality gate and the exit statuses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "harness/app/compare/comparison.h"
#include "harness/app/run_folder/run_folder.h"
#include "harness/core/input_error.h"
#include "harness/core/render_switches.h"
#include "tests/support/process.h"

namespace shadebench {
namespace {
namespace fs = std::filesystem;

// A multiplicative jitter of up to +-1% per frame, fixed by its seed (runs are reproducible).
struct Jitter {
  uint64_t state;
  double operator()() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return 1.0 + 0.02 * (static_cast<double>(state >> 11) * 0x1.0p-53 - 0.5);
  }
};

constexpr int kCases = 24;
std::string id_of(int c) { return "spheres-t" + std::to_string(1000 * (c + 1)) + "-l1-pixel-64x36"; }

// A run folder of kCases cases and `processes` finished processes of 5 frames each: case c in process p
// takes base(c) * time(c, p) ms, and the calibration 2 ms * calibration(p) (1 when not given).
RunFolder make_run(const std::string& dir, size_t processes, const std::function<double(int, uint32_t)>& time,
                   const std::function<double(uint32_t)>& calibration = {}, uint64_t seed = 1) {
  RunFolder run;
  run.dir = dir;
  fs::create_directories(dir);
  run.meta = {{"schema", kRunSchema},
              {"gl", {{"renderer", "llvmpipe"}, {"version", "4.5"}, {"software_rasteriser", true}}},
              {"clock", "wall"},
              {"cpu", {{"affinity", "1"}}},
              {"calibration", {{"version", 2}}},
              {"config", {{"processes", processes}}},
              {"processes", nlohmann::json::array()}};
  run.meta["config"].update(to_json(RenderSwitches{}));
  Jitter jitter{seed};
  for (int c = 0; c < kCases; ++c) {
    CaseResult r;
    r.id = id_of(c), r.scene = "spheres", r.variant = "pixel", r.backend = "egl", r.color_format = "rgba8", r.clock = "wall";
    r.triangles = 1000 * (c + 1), r.lights = 1, r.width = 64, r.height = 36, r.draw_path = "elements";
    r.nan_pixels = 0, r.inf_pixels = 0;
    r.error.emplace().interior_rmse = 0.01;
    run.cases.push_back(r);
  }
  for (uint32_t p = 1; p <= processes; ++p) {
    run.meta["processes"].push_back({{"index", p}, {"end", "done"}});
    for (int c = 0; c < kCases; ++c)
      for (uint32_t f = 0; f < 5; ++f) {
        const double ms = (1.0 + 0.1 * c) * time(c, p) * jitter();
        run.frames[id_of(c)].push_back({p, 1, f, ms, ms, 0.0});
      }
    for (uint32_t f = 0; f < 3; ++f) {
      const double ms = 2.0 * (calibration ? calibration(p) : 1.0) * jitter();
      run.calibration.push_back({p, 1, f, ms, ms, 0.0});
    }
  }
  write_tables(run);
  write_meta(run);
  return run;
}

// Process k's own draw: a seeded shift of up to +-1.5% that every case of that process shares.
double draw(uint32_t p, uint64_t seed) {
  Jitter j{p * 7919 + seed};
  j();
  return 1.0 + 1.5 * (j() - 1.0);
}

const auto same = [](int, uint32_t p) { return draw(p, 11); };

Comparison compare(const RunFolder& a, const RunFolder& b) { return compare_runs(a, b, CompareOptions{}); }

TEST(Compare, TheSameWorkAgainIsUnchanged) {
  const std::string d = test::temp_dir("same");
  const Comparison c = compare(make_run(d + "/a", 15, same), make_run(
                                                                 d + "/b", 15, [](int, uint32_t p) { return draw(p, 12); }, {}, 2));
  EXPECT_FALSE(c.paired);
  EXPECT_EQ(c.family, 25u);        // 24 cases and the suite
  EXPECT_EQ(c.min_processes, 8u);  // 2 / C(16, 8) = 1.6e-4 is the first n a side below 0.01 / 25
  EXPECT_EQ(c.regressions, 0u);
  EXPECT_EQ(c.inconclusive, 0u) << c.cases[0].note;
  EXPECT_EQ(c.suite.verdict, Verdict::Unchanged);
  EXPECT_EQ(c.exit_status(), 0);
}

TEST(Compare, EveryCaseTwentyPercentSlowerIsARegression) {
  const std::string d = test::temp_dir("slower");
  const Comparison c = compare(make_run(d + "/a", 15, same), make_run(
                                                                 d + "/b", 15, [](int, uint32_t p) { return 1.2 * draw(p, 12); }, {}, 2));
  EXPECT_EQ(c.regressions, 24u);
  EXPECT_EQ(c.suite.verdict, Verdict::Regression);
  EXPECT_NEAR(c.suite.ratio, 1.2, 0.01);
  EXPECT_EQ(c.exit_status(), 1);
}

TEST(Compare, TwoPercentSlowerIsUnchanged) {
  const std::string d = test::temp_dir("two");
  const Comparison c = compare(make_run(d + "/a", 15, same), make_run(
                                                                 d + "/b", 15, [](int, uint32_t p) { return 1.02 * draw(p, 12); }, {}, 2));
  EXPECT_EQ(c.regressions, 0u);
  EXPECT_EQ(c.suite.verdict, Verdict::Unchanged);  // significant or not, within the threshold
  EXPECT_LT(c.suite.hi, 1.05);
  EXPECT_EQ(c.exit_status(), 0);
}

TEST(Compare, ThreeProcessesCannotJudgeEvenThirtyPercent) {
  // The quick preset's single process (or 3) can never reach Holm's first level: inconclusive, exit 3,
  // and the suite's ratio is still shown.
  const std::string d = test::temp_dir("few");
  const Comparison c = compare(make_run(d + "/a", 3, same), make_run(
                                                                d + "/b", 3, [](int, uint32_t) { return 1.3; }, {}, 2));
  EXPECT_EQ(c.regressions, 0u);
  EXPECT_EQ(c.inconclusive, 24u);
  EXPECT_EQ(c.suite.verdict, Verdict::Inconclusive);
  EXPECT_NEAR(c.suite.ratio, 1.3, 0.03);
  EXPECT_NE(c.suite.note.find("needs 8 a side"), std::string::npos) << c.suite.note;
  EXPECT_EQ(c.exit_status(), 3);
}

TEST(Compare, TheSidesOfOneAbArePairedAndThePairingCancelsTheMachine) {
  // The machine swings by up to 30% from one pair of processes to the next, the same for both sides of
  // a pair; the new build is 8% slower. Paired, that is a regression; as independent runs it cannot be told.
  const std::string d = test::temp_dir("paired");
  auto machine = [](uint32_t p) { return 1.0 + 0.3 * std::sin(1.7 * p); };
  const RunFolder a = make_run(
      d + "/a", 15, [&](int, uint32_t p) { return machine(p) * draw(p, 11); }, machine);
  const RunFolder b = make_run(
      d + "/b", 15, [&](int, uint32_t p) { return 1.08 * machine(p) * draw(p, 12); }, machine, 2);
  const Comparison independent = compare(a, b);
  EXPECT_FALSE(independent.paired);
  EXPECT_EQ(independent.regressions, 0u);
  EXPECT_NE(independent.exit_status(), 1);
  std::ofstream(d + "/ab.json") << R"({"a": "a", "b": "b"})";
  const Comparison paired = compare(a, b);
  EXPECT_TRUE(paired.paired);
  EXPECT_EQ(paired.min_processes, 13u);  // 2 / 2^13 = 2.4e-4 is the first below 0.01 / 25
  EXPECT_EQ(paired.regressions, 24u);
  EXPECT_EQ(paired.suite.verdict, Verdict::Regression);
  EXPECT_EQ(paired.exit_status(), 1);
}

TEST(Compare, APairThatStraddledAChangeOfMachineStateIsLeftOut) {
  // In pairs 3, 9 and 16 the machine switched to a state 40% slower between the pair's two processes
  // (the calibration shows it); in the others both processes shared a state. The new build is 8% slower.
  const std::string d = test::temp_dir("straddle");
  auto slow_in_b = [](uint32_t p) { return p == 3 || p == 9 || p == 16 ? 1.4 : 1.0; };
  const RunFolder a = make_run(d + "/a", 20, [](int, uint32_t p) { return draw(p, 11); });
  const RunFolder b = make_run(
      d + "/b", 20, [&](int, uint32_t p) { return 1.08 * slow_in_b(p) * draw(p, 12); }, slow_in_b, 2);
  std::ofstream(d + "/ab.json") << R"({"a": "a", "b": "b"})";
  const Comparison c = compare(a, b);
  EXPECT_EQ(c.pairs, 20u);
  EXPECT_EQ(c.dropped_pairs, (std::vector<uint32_t>{3, 9, 16}));
  EXPECT_EQ(c.suite.n_base, 17u);
  EXPECT_EQ(c.regressions, 24u);
  EXPECT_NEAR(c.suite.ratio, 1.08, 0.01);
}

TEST(Compare, RunsOfDifferentTimesWhoseCalibrationMovedAreInconclusive) {
  // Every case 10% slower in the new run and the calibration 5%: the machine, or the build? Runs that
  // were not interleaved cannot tell, and say so (exit 3) rather than correct for it or flag it.
  // (Between the sides of one ab: the next test.)
  const std::string d = test::temp_dir("moved");
  const RunFolder a = make_run(d + "/a", 15, same);
  const RunFolder b = make_run(
      d + "/b", 15, [](int, uint32_t p) { return 1.1 * draw(p, 12); }, [](uint32_t) { return 1.05; }, 2);
  const Comparison c = compare(a, b);
  EXPECT_TRUE(c.calibration_moved);
  EXPECT_NEAR(c.calibration.ratio, 1.05, 0.01);
  EXPECT_EQ(c.regressions, 0u);
  EXPECT_NE(c.cases[0].note.find("the calibration moved by +"), std::string::npos) << c.cases[0].note;
  EXPECT_EQ(c.exit_status(), 3);
}

TEST(Compare, BetweenTheSidesOfAnAbOnlyACalibrationTheBuildsMoveGates) {
  // Interleaved, a calibration 3% apart is shown but does not gate: both sides saw the same machine.
  // One 7% apart (past half the pair tolerance) means the builds measure the frozen workload
  // differently, and then it cannot vouch for the pairs: inconclusive.
  const std::string d = test::temp_dir("abcalibration");
  const RunFolder a = make_run(d + "/a", 15, same);
  const RunFolder near = make_run(
      d + "/b", 15, [](int, uint32_t p) { return 1.1 * draw(p, 12); }, [](uint32_t) { return 1.03; }, 2);
  std::ofstream(d + "/ab.json") << R"({"a": "a", "b": "b"})";
  const Comparison shown = compare(a, near);
  EXPECT_FALSE(shown.calibration_moved);
  EXPECT_TRUE(shown.dropped_pairs.empty());
  EXPECT_EQ(shown.regressions, 24u);
  const RunFolder far = make_run(
      d + "/b", 15, [](int, uint32_t p) { return 1.1 * draw(p, 12); }, [](uint32_t) { return 1.07; }, 2);
  const Comparison q = compare(a, far);
  EXPECT_TRUE(q.calibration_moved);
  EXPECT_EQ(q.calibration_tolerance, kPairTolerance / 2);
  EXPECT_EQ(q.regressions, 0u);
  EXPECT_NE(q.cases[0].note.find("the builds do not measure the calibration alike"), std::string::npos) << q.cases[0].note;
  EXPECT_EQ(q.exit_status(), 3);
}

TEST(Compare, TheSuiteOfMergedShardsTakesTheIthProcessOfEveryCase) {
  // As merge leaves them: the first 12 cases measured by processes 1-15, the others by 16-30.
  const std::string d = test::temp_dir("merged");
  const RunFolder a = make_run(d + "/a", 15, same);
  RunFolder m = make_run(
      d + "/m", 30, [](int, uint32_t p) { return draw(p, 12); }, {}, 2);
  for (int c = 0; c < kCases; ++c) {
    auto& f = m.frames[id_of(c)];
    f.erase(std::remove_if(f.begin(), f.end(), [c](const FrameRecord& r) { return (c < 12) != (r.process <= 15); }), f.end());
  }
  write_tables(m);
  const Comparison c = compare(a, m);
  EXPECT_EQ(c.suite.n_new, 15u);
  EXPECT_EQ(c.suite.verdict, Verdict::Unchanged);
  EXPECT_EQ(c.exit_status(), 0);
}

TEST(Compare, QualityIsGatedWhateverTheTime) {
  const std::string d = test::temp_dir("quality");
  const RunFolder a = make_run(d + "/a", 3, same);
  RunFolder b = make_run(d + "/b", 3, same, {}, 2);
  b.cases[4].error->interior_rmse = 0.0102;  // +2%
  b.cases[5].nan_pixels = 3;
  b.cases[6].status = CaseStatus::Failed, b.cases[6].note = "GL out of memory";
  b.cases[7].status = CaseStatus::Skipped, b.cases[7].note = "no chart";
  write_tables(b);
  const Comparison c = compare(a, b);
  EXPECT_EQ(c.quality_regressions, 4u);
  EXPECT_NE(c.cases[7].quality_note.find("ok -> skipped: no chart"), std::string::npos) << c.cases[7].quality_note;
  EXPECT_EQ(c.exit_status(), 1);  // a regression, although the timing is inconclusive
  EXPECT_NE(c.cases[6].quality_note.find("ok -> failed: GL out of memory"), std::string::npos) << c.cases[6].quality_note;
}

TEST(Compare, CasesOnOneSideOnlyAreListed) {
  const std::string d = test::temp_dir("onesided");
  const RunFolder a = make_run(d + "/a", 15, same);
  RunFolder b = make_run(d + "/b", 15, same, {}, 2);
  b.cases[0].lights = 8;  // another configuration
  write_tables(b);
  const Comparison c = compare(a, b);
  EXPECT_EQ(c.only_in_baseline, (std::vector<std::string>{id_of(0)}));
  EXPECT_EQ(c.only_in_new, (std::vector<std::string>{id_of(0)}));
  EXPECT_EQ(c.cases.size(), 23u);
  EXPECT_EQ(c.exit_status(), 3);  // nothing vouches for the case the new run lacks
  EXPECT_EQ(compare(b, a).exit_status(), 3);
}

// A case's specialisation is part of what it is: the folded program's times are not the buffered one's.
TEST(Compare, CasesMatchOnTheirSpecialisation) {
  const std::string d = test::temp_dir("specialisation");
  const RunFolder a = make_run(d + "/a", 15, same);
  RunFolder b = make_run(d + "/b", 15, same, {}, 2);
  b.cases[0].specialization = "constant";
  write_tables(b);
  const Comparison c = compare(a, b);
  EXPECT_EQ(c.only_in_baseline, (std::vector<std::string>{id_of(0)}));
  EXPECT_EQ(c.only_in_new, (std::vector<std::string>{id_of(0)}));
  EXPECT_EQ(c.cases.size(), 23u);
}

// Runs whose switches change every case's work (culling, guards, ...) do not compare, in one line;
// a switch that changes only what set-up costs (the program cache) does not stop them. Every switch of
// harness/core/render_switches.h, from its row.
TEST(Compare, RunsThatDifferInASwitchAreRefused) {
  const std::string d = test::temp_dir("switches");
  const RunFolder a = make_run(d + "/a", 5, same), b0 = make_run(d + "/b", 5, same, {}, 2);
  size_t identity = 0;
  for (const RenderSwitchInfo& s : render_switch_table()) {
    RunFolder b = b0;
    b.meta["config"][s.json_key] = s.json_value(!s.on_by_default);
    identity += s.identity;
    if (!s.identity) {
      EXPECT_NO_THROW(compare(a, b)) << s.json_key;
      continue;
    }
    try {
      compare(a, b);
      ADD_FAILURE() << s.json_key << " differs, yet the runs compared";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("differ in config.") + s.json_key + " ("), std::string::npos) << e.what();
    }
  }
  EXPECT_GE(identity, 5u);
}

TEST(CompareCli, ExitStatusesZeroOneTwoThree) {
  const std::string d = test::temp_dir("cli");
  make_run(d + "/a", 15, same);
  make_run(
      d + "/same", 15, [](int, uint32_t p) { return draw(p, 12); }, {}, 2);
  make_run(
      d + "/slow", 15, [](int, uint32_t p) { return 1.2 * draw(p, 12); }, {}, 3);
  make_run(d + "/few", 3, same, {}, 4);
  EXPECT_EQ(test::run_shadebench("compare " + d + "/a " + d + "/same").exit_status, 0);
  auto slow = test::run_shadebench("compare " + d + "/a " + d + "/slow --json " + d + "/c.json");
  EXPECT_EQ(slow.exit_status, 1);
  EXPECT_NE(slow.out.find("REGRESSION (exit 1)"), std::string::npos) << slow.out;
  EXPECT_NE(test::read_file(d + "/c.json").find("\"exit_status\": 1"), std::string::npos);
  EXPECT_EQ(test::run_shadebench("compare " + d + "/a " + d + "/few").exit_status, 3);
  EXPECT_EQ(test::run_shadebench("compare " + d + "/a " + d + "/slow --threshold 30").exit_status, 0);
  auto missing = test::run_shadebench("compare " + d + "/a " + d + "/nothing");
  EXPECT_EQ(missing.exit_status, 2);
  EXPECT_NE(missing.err.find("no such run folder"), std::string::npos) << missing.err;
  RunFolder other = make_run(d + "/other", 15, same, {}, 5);
  other.meta["gl"]["renderer"] = "NVIDIA H100";
  write_meta(other);
  auto renderer = test::run_shadebench("compare " + d + "/a " + d + "/other");
  EXPECT_EQ(renderer.exit_status, 2);
  EXPECT_NE(renderer.err.find("the renderer differs"), std::string::npos) << renderer.err;
  EXPECT_EQ(test::run_shadebench("compare " + d + "/a " + d + "/other --allow-machine-change").exit_status, 0);
  EXPECT_EQ(test::run_shadebench("compare " + d + "/a " + d + "/same --alpha 2").exit_status, 2);
}

}  // namespace
}  // namespace shadebench
