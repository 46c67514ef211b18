// Sweeps that grow past one run: --shard, merge, --resume.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "harness/output/atomic_file.h"
#include "harness/output/csv.h"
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
  EXPECT_EQ(all.size(), 7u);  // calibration + 6 cases
  EXPECT_EQ(s1.size() + s2.size(), all.size() + 1);  // each shard has its calibration
  for (const auto& id : s1)
    if (id != "calibration") EXPECT_FALSE(s2.count(id)) << id;
  auto merged = test::run_shadebench("merge " + d + "/merged " + d + "/s1 " + d + "/s2");
  ASSERT_EQ(merged.exit_status, 0) << merged.err;
  EXPECT_EQ(ids(results(d + "/merged")), all);
  CsvTable m = results(d + "/merged");
  EXPECT_EQ(m.rows[0][m.column("case")], "calibration");
  EXPECT_EQ(m.rows[0][m.column("rounds_measured")], "2003");  // shard 2's rounds are renumbered 2001..2003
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
  for (size_t i = 1; i + 2 < full.rows.size(); ++i) EXPECT_EQ(done.rows[i], full.rows[i]) << "finished case re-run";
  EXPECT_EQ(done.rows.back()[0], last);
  for (const auto& row : done.rows) EXPECT_EQ(row[done.column("rounds_measured")], "3") << row[0];
}

}  // namespace
}  // namespace shadebench
