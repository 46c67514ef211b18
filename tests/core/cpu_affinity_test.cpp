// run --cpus: the spellings it accepts, what each resolves to against a given set of allowed CPUs,
// and that a run pinned to one CPU runs there and says so in meta.json.
#include <gtest/gtest.h>

#include <sched.h>

#include <nlohmann/json.hpp>

#include "harness/core/input_error.h"
#include "harness/core/cpu_affinity.h"
#include "tests/test_support.h"

namespace shadebench {
namespace {

TEST(CpuAffinity, ResolvesAllLastAndLists) {
  const std::vector<int> allowed = {0, 1, 2, 3, 6, 7};
  EXPECT_TRUE(resolve_cpus("all", allowed).empty());  // the mask is left alone
  EXPECT_EQ(resolve_cpus("last", allowed), std::vector<int>({7}));
  EXPECT_EQ(resolve_cpus("2", allowed), std::vector<int>({2}));
  EXPECT_EQ(resolve_cpus("7,0-2", allowed), std::vector<int>({0, 1, 2, 7}));
  EXPECT_EQ(resolve_cpus("1,1,0-1", allowed), std::vector<int>({0, 1}));  // duplicates once
}

TEST(CpuAffinity, RefusesWhatItCannotPin) {
  const std::vector<int> allowed = {0, 1, 2, 3, 6, 7};
  for (const char* bad : {"4", "5-6", "", ",", "0,", "-1", "a", "1-", "3-2", "99999", "last1"})
    EXPECT_THROW(resolve_cpus(bad, allowed), InputError) << "'" << bad << "'";
  EXPECT_THROW(resolve_cpus("last", {}), InputError);
}

TEST(CpuAffinity, ParsesWhatItFormats) {
  EXPECT_EQ(parse_cpu_list("0-3,6-7,9", "x"), std::vector<int>({0, 1, 2, 3, 6, 7, 9}));
  EXPECT_EQ(parse_cpu_list("1", "x"), std::vector<int>({1}));
  EXPECT_THROW(parse_cpu_list("", "x"), InputError);
  EXPECT_THROW(parse_cpu_list("2-1", "x"), InputError);
}

TEST(CpuAffinity, FormatsRanges) {
  EXPECT_EQ(format_cpu_list({}), "");
  EXPECT_EQ(format_cpu_list({3}), "3");
  EXPECT_EQ(format_cpu_list({0, 1, 2, 3, 6, 7, 9}), "0-3,6-7,9");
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
  auto r = test::run_shadebench("run --triangles 1e3 --lights 1 --size 64x36 --variants simple --frames 3 --min-time 0 "
                                "--rounds 1 --quiet --no-error --cpus last --out " + out);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  auto meta = nlohmann::json::parse(test::read_file(out + "/meta.json"));
  EXPECT_EQ(meta["cpu"]["affinity"], std::to_string(last));  // read after pinning, in the run itself
  EXPECT_EQ(meta["config"]["cpus"], "last");
}

}  // namespace
}  // namespace shadebench
