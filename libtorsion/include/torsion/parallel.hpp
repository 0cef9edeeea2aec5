/// @file
/// Work split over threads by index: thread t gets the contiguous range
/// [count·t/threads, count·(t+1)/threads). Which thread computes an item never changes its
/// result, which is how every batch in libtorsion stays bit-identical for any thread count.
#pragma once

#include <algorithm>
#include <thread>
#include <vector>

namespace torsion {

/// Calls work(begin, end) on up to `threads` threads (on this one if a single range).
template <typename Work>
void ParallelRanges(int count, int threads, Work work) {
  threads = std::max(1, std::min(threads, count));
  if (threads == 1) {
    work(0, count);
    return;
  }
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back(work, count * t / threads, count * (t + 1) / threads);
  for (auto& thread : pool) thread.join();
}

}  // namespace torsion
