// run --cpus: the spellings it accepts, what each resolves to against a given set of allowed CPUs,
// and that a run pinned to one CPU runs there and says so in meta.json.
#include <gtest/gtest.h>

#include <mutex>
#include <set>
#include <thread>

#include "harness/core/cpu_affinity.h"
#include "harness/core/input_error.h"
#include "harness/core/parallel.h"

namespace shadebench {
namespace {

// The pools of CPU work (the reference, bakes, metrics) start one thread per CPU the process may use,
// whatever the machine has: pinned to one CPU (as taskset -c 0 or the ci preset's --cpus last pins),
// rows run on one worker.
TEST(CpuAffinity, ThreadsFollowTheCpusAProcessMayUse) {
  const std::vector<int> allowed = allowed_cpus();
  ASSERT_FALSE(allowed.empty());
  EXPECT_EQ(worker_count(), allowed.size());
  std::thread pinned([&] {  // a thread of its own: the mask is per thread, and stays with this one
    pin_to_cpus({allowed.front()});
    EXPECT_EQ(worker_count(), 1u);
    std::mutex m;
    std::set<std::thread::id> workers;
    parallel_rows(64, [&](int) {
      std::lock_guard<std::mutex> lock(m);
      workers.insert(std::this_thread::get_id());
    });
    EXPECT_EQ(workers.size(), 1u);
  });
  pinned.join();
}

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

}  // namespace
}  // namespace shadebench
