#pragma once
// Runs f(row) for rows 0..rows-1 on every core, rows interleaved across threads (so that costly rows,
// e.g. the ones crossing many objects, spread evenly). Used by the reference, the baker and the metrics.
#include <algorithm>
#include <thread>
#include <vector>

namespace shadebench {
template <class F>
void parallel_rows(int rows, F f) {
  const unsigned n = std::max(1u, std::min(std::thread::hardware_concurrency(), 64u));
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < n; ++t)
    pool.emplace_back([&, t] {
      for (int r = static_cast<int>(t); r < rows; r += static_cast<int>(n)) f(r);
    });
  for (auto& th : pool) th.join();
}
}  // namespace shadebench
