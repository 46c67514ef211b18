#pragma once
// Runs f(row) for rows 0..rows-1 on every CPU the process may use (worker_count()), rows interleaved across threads (so that costly rows,
// e.g. the ones crossing many objects, spread evenly). Used by the reference, the baker and the metrics.
// An exception in any row stops the other threads at their next row and is rethrown to the caller.
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "harness/core/cpu_affinity.h"

namespace shadebench {
template <class F>
void parallel_rows(int rows, F f) {
  const unsigned n = worker_count();
  std::vector<std::thread> pool;
  std::atomic<bool> failed{false};
  std::exception_ptr first;
  std::mutex m;
  for (unsigned t = 0; t < n; ++t)
    pool.emplace_back([&, t] {
      try {
        for (int r = static_cast<int>(t); r < rows && !failed.load(std::memory_order_relaxed); r += static_cast<int>(n)) f(r);
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        if (!first) first = std::current_exception();
        failed = true;
      }
    });
  for (auto& th : pool) th.join();
  if (first) std::rethrow_exception(first);
}
}  // namespace shadebench
