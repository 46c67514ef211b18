// Sweeps that grow past one run: --shard, merge, --resume, --processes.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>

#include "harness/core/atomic_file.h"
#include "harness/core/csv.h"
#include "tests/test_support.h"

namespace shadebench {
namespace {
namespace fs = std::filesystem;

const std::string kSweep =
    "run --triangles 1e3,4e3 --lights 1 --size 64x36 --variants simple,pixel,lightmap --frames 3 --min-time 0 --rounds 3 "
    "--quiet --ref-cache none ";

CsvTable results(const std::string& dir) { return parse_csv(test::read_file(dir + "/results.csv"), dir); }
std::set<std::string> ids(const CsvTable& t) {
  std::set<std::string> s;
  for (const auto& r : t.rows) s.insert(r[t.column("case")]);
  return s;
}

TEST(Shard, SlicesAreDisjointAndMergeIntoTheWholeSweep) {
  std::string d = test::temp_dir("shards");
  ASSERT_EQ(test::run_shadebench(kSweep + "--out " + d + "/all").exit_status, 0);
  ASSERT_EQ(test::run_shadebench(kSweep + "--shard 1/2 --out " + d + "/s1").exit_status, 0);
  ASSERT_EQ(test::run_shadebench(kSweep + "--shard 2/2 --out " + d + "/s2").exit_status, 0);
  auto all = ids(results(d + "/all")), s1 = ids(results(d + "/s1")), s2 = ids(results(d + "/s2"));
  EXPECT_EQ(all.size(), 9u);  // the three calibrations + 6 cases
  EXPECT_EQ(s1.size() + s2.size(), all.size() + 3);  // each shard has its calibrations (and a lightmap)
  for (const auto& id : s1)
    if (id.rfind("calibration", 0) != 0) EXPECT_FALSE(s2.count(id)) << id;
  auto merged = test::run_shadebench("merge " + d + "/merged " + d + "/s1 " + d + "/s2");
  ASSERT_EQ(merged.exit_status, 0) << merged.err;
  EXPECT_EQ(ids(results(d + "/merged")), all);
  CsvTable m = results(d + "/merged");
  EXPECT_EQ(m.rows[0][m.column("case")], "calibration");
  EXPECT_EQ(m.rows[0][m.column("rounds_measured")], "2003");  // shard 2's rounds are renumbered 2001..2003
  EXPECT_EQ(m.rows[1][m.column("case")], "calibration-dense");
  EXPECT_EQ(m.rows[1][m.column("rounds_measured")], "2003");
  EXPECT_EQ(m.rows[1][m.column("frames")], "30");  // 5 a round, 3 rounds, 2 shards
  EXPECT_EQ(m.rows[2][m.column("case")], "calibration-texture");
  EXPECT_EQ(m.rows[2][m.column("frames")], "18");  // 3 before each shard's lightmap, 3 rounds, 2 shards
  EXPECT_TRUE(fs::exists(d + "/merged/images/spheres-t4000-l1-pixel-64x36.heat.png"));
  auto cmp = test::run_shadebench("compare " + d + "/all " + d + "/merged");
  EXPECT_NE(cmp.exit_status, 2) << cmp.err;
  EXPECT_NE(cmp.out.find("6 matched cases"), std::string::npos) << cmp.out;
}

TEST(Shard, MergeRefusesMixedConfigurationsAndDuplicates) {
  std::string d = test::temp_dir("mixed");
  ASSERT_EQ(test::run_shadebench(kSweep + "--shard 1/2 --out " + d + "/a").exit_status, 0);
  ASSERT_EQ(test::run_shadebench(kSweep + "--shard 2/2 --rounds 2 --out " + d + "/b").exit_status, 0);
  auto mixed = test::run_shadebench("merge " + d + "/m " + d + "/a " + d + "/b");
  EXPECT_EQ(mixed.exit_status, 2);
  EXPECT_NE(mixed.err.find("another configuration"), std::string::npos) << mixed.err;
  auto twice = test::run_shadebench("merge " + d + "/m2 " + d + "/a " + d + "/a");
  EXPECT_EQ(twice.exit_status, 2);
  EXPECT_NE(twice.err.find("appears in more than one run"), std::string::npos) << twice.err;
  EXPECT_EQ(test::run_shadebench(kSweep + "--shard 3/2 --out " + d + "/bad").exit_status, 2);
}

TEST(Resume, KeepsFinishedCasesAndRunsOnlyWhatIsMissing) {
  std::string d = test::temp_dir("resume");
  ASSERT_EQ(test::run_shadebench(kSweep + "--out " + d + "/full").exit_status, 0);
  // Simulate an interruption: the last case never ran, the one before it lost its third round.
  fs::copy(d + "/full", d + "/cut", fs::copy_options::recursive);
  CsvTable r = results(d + "/cut");
  const std::string last = r.rows.back()[0], partial = r.rows[r.rows.size() - 2][0];
  r.rows.pop_back();
  write_file_atomic(d + "/cut/results.csv", to_csv(r));
  CsvTable f = parse_csv(test::read_file(d + "/cut/frames.csv"), "frames.csv");
  CsvTable kept = f;
  kept.rows.clear();
  for (const auto& row : f.rows)
    if (row[0] != last && !(row[0] == partial && row[1] == "3")) kept.rows.push_back(row);
  write_file_atomic(d + "/cut/frames.csv", to_csv(kept));

  auto again = test::run_shadebench(kSweep + "--out " + d + "/cut");
  EXPECT_EQ(again.exit_status, 2);  // an existing run is never overwritten without --resume
  EXPECT_NE(again.err.find("--resume"), std::string::npos);
  auto other = test::run_shadebench(kSweep + "--lights 8 --resume --out " + d + "/cut");
  EXPECT_EQ(other.exit_status, 2);
  EXPECT_NE(other.err.find("another configuration"), std::string::npos) << other.err;

  auto resumed = test::run_shadebench(kSweep + "--resume --out " + d + "/cut");
  ASSERT_EQ(resumed.exit_status, 0) << resumed.err;
  CsvTable full = results(d + "/full"), done = results(d + "/cut");
  ASSERT_EQ(done.rows.size(), full.rows.size());
  for (size_t i = 3; i + 2 < full.rows.size(); ++i) EXPECT_EQ(done.rows[i], full.rows[i]) << "finished case re-run";
  EXPECT_EQ(done.rows.back()[0], last);
  for (const auto& row : done.rows) EXPECT_EQ(row[done.column("rounds_measured")], "3") << row[0];
}

size_t count_of(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Every column that scoring and set-up fill, which a later process must keep as the first one wrote it.
const char* const kScoreColumns[] = {"rmse", "ssim", "flip_mean", "interior_rmse", "coverage", "nan_pixels",
                                     "inf_pixels", "draw_path", "status", "triangles"};

TEST(Processes, MeasureTheRoundsOfOneRunFolderInFreshProcesses) {
  std::string d = test::temp_dir("processes");
  auto one = test::run_shadebench(kSweep + "--out " + d + "/one");
  ASSERT_EQ(one.exit_status, 0) << one.err;
  auto three = test::run_shadebench(kSweep + "--processes 3 --out " + d + "/three");
  ASSERT_EQ(three.exit_status, 0) << three.err;
  EXPECT_EQ(count_of(three.out, "run folder:"), 1u) << three.out;  // one summary, from the last process
  CsvTable a = results(d + "/one"), b = results(d + "/three");
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (size_t i = 0; i < a.rows.size(); ++i) {
    EXPECT_EQ(b.rows[i][b.column("rounds_measured")], "3") << b.rows[i][0];
    if (i < 3) continue;  // the calibration rows have no scores
    for (const char* col : kScoreColumns) EXPECT_EQ(b.rows[i][b.column(col)], a.rows[i][a.column(col)]) << b.rows[i][0] << " " << col;
  }
  // Every case has frames in each of the three rounds, each round measured by its own process.
  CsvTable f = parse_csv(test::read_file(d + "/three/frames.csv"), "frames.csv");
  std::set<std::pair<std::string, std::string>> case_rounds;
  for (const auto& row : f.rows) case_rounds.insert({row[0], row[1]});
  EXPECT_EQ(case_rounds.size(), 9u * 3u);  // the dense and texture calibrations too
  EXPECT_NE(test::read_file(d + "/three/meta.json").find("\"processes\": 3"), std::string::npos);
  // Each process counts t_s from its own first timed round: a later round starts at a smaller t_s than
  // the round before it ended, which in one process it never does.
  auto round_starts = [](const CsvTable& frames) {
    std::map<int, std::pair<double, double>> span;  // round -> (first, last) t_s of the calibration
    for (const auto& row : frames.rows) {
      if (row[0] != "calibration") continue;
      const int round = std::stoi(row[1]);
      const double t = std::stod(row[5]);
      auto it = span.emplace(round, std::make_pair(t, t)).first;
      it->second.first = std::min(it->second.first, t), it->second.second = std::max(it->second.second, t);
    }
    return span;
  };
  auto three_spans = round_starts(f);
  auto one_spans = round_starts(parse_csv(test::read_file(d + "/one/frames.csv"), "frames.csv"));
  for (int r : {2, 3}) {
    EXPECT_LT(three_spans.at(r).first, three_spans.at(r - 1).second) << "round " << r;
    EXPECT_GT(one_spans.at(r).first, one_spans.at(r - 1).second) << "round " << r;
  }
}

TEST(Processes, AProcessThatStopsEarlyLeavesTheRestToResume) {
  std::string d = test::temp_dir("stop");
  auto first = test::run_shadebench(kSweep + "--stop-after-round 1 --out " + d + "/run");
  ASSERT_EQ(first.exit_status, 0) << first.err;
  EXPECT_EQ(first.out.find("run folder:"), std::string::npos) << first.out;
  CsvTable part = results(d + "/run");
  for (const auto& row : part.rows) EXPECT_EQ(row[part.column("rounds_measured")], "1") << row[0];
  auto rest = test::run_shadebench(kSweep + "--resume --out " + d + "/run");
  ASSERT_EQ(rest.exit_status, 0) << rest.err;
  CsvTable done = results(d + "/run");
  ASSERT_EQ(done.rows.size(), part.rows.size());
  for (size_t i = 0; i < done.rows.size(); ++i) {
    EXPECT_EQ(done.rows[i][done.column("rounds_measured")], "3") << done.rows[i][0];
    if (i < 3) continue;  // each process compiles the calibrations anew and says so
    // The scores and set-up times are the first process's, kept, not measured again.
    for (const char* col : {"rmse", "ssim", "compile_ms", "upload_ms", "reference_ms", "draw_path"})
      EXPECT_EQ(done.rows[i][done.column(col)], part.rows[i][part.column(col)]) << done.rows[i][0] << " " << col;
  }
}

TEST(Processes, BadCountsExitTwoNamingTheOption) {
  std::string d = test::temp_dir("badprocesses");
  for (const std::string bad : {"--processes 0", "--processes 4", "--stop-after-round 4", "--processes 2 --no-timing"}) {
    auto r = test::run_shadebench(kSweep + bad + " --out " + d + "/x");
    EXPECT_EQ(r.exit_status, 2) << bad;
    EXPECT_NE(r.err.find(bad.substr(0, bad.find(' '))), std::string::npos) << bad << ": " << r.err;
    EXPECT_EQ(count_of(r.err, "\n"), 1u) << bad << ": " << r.err;
    EXPECT_FALSE(fs::exists(d + "/x/results.csv")) << bad;
  }
  // The ci preset's 3 processes follow fewer explicit rounds instead of refusing them.
  auto ci = test::run_shadebench("run --preset ci --rounds 2 --triangles 1e3 --lights 1 --variants simple --size 64x36 "
                                 "--frames 2 --min-time 0 --quiet --ref-cache none --out " + d + "/ci");
  ASSERT_EQ(ci.exit_status, 0) << ci.err;
  EXPECT_NE(test::read_file(d + "/ci/meta.json").find("\"processes\": 2"), std::string::npos);
}

}  // namespace
}  // namespace shadebench
