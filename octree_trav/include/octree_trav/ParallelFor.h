#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>

#include "octree_trav/WorkerPool.h"

namespace octotrav {

/// Runs f(i) for i in [0, n) on up to `threads` threads (the calling one and WorkerPool's
/// helpers), in `threads` contiguous shares: no lock and no shared write in the loop (f writes
/// only its own slot). A share goes to whichever thread takes it first, and a thread that finds
/// no helper free does them all. Small batches run on the calling thread, where waking a helper
/// would cost more than it saves.
template <typename F>
void parallelFor(std::size_t n, unsigned threads, F&& f, std::size_t min_per_thread = 512) {
  const std::size_t t = std::max<std::size_t>(
      1, std::min<std::size_t>(threads, n / std::max<std::size_t>(1, min_per_thread)));
  if (t <= 1) {
    for (std::size_t i = 0; i < n; ++i) f(i);
    return;
  }
  const std::size_t share = (n + t - 1) / t;
  std::atomic<std::size_t> next{0};
  WorkerPool::shared().run(static_cast<unsigned>(t - 1), [&] {
    for (;;) {
      const std::size_t k = next.fetch_add(1, std::memory_order_relaxed);
      if (k >= t) return;
      const std::size_t a = k * share, b = std::min(n, a + share);
      for (std::size_t i = a; i < b; ++i) f(i);
    }
  });
}

/// parallelForBalanced (below) with state per thread; defined after it.
template <typename Make, typename F>
void parallelForBalancedWith(std::size_t n, unsigned threads, Make&& make, F&& f,
                             std::size_t grain = 64, std::size_t min_per_thread = 512);

/// parallelFor for items of very uneven cost (an estimate whose support grew to 3.2 m costs 20
/// times one that did not, and such voxels lie together): the threads take chunks of `grain`
/// items from a shared counter as they finish, so none idles while another has a long run
/// left. f(i) still writes only its own slot, so the result does not depend on the schedule.
template <typename F>
void parallelForBalanced(std::size_t n, unsigned threads, F&& f, std::size_t grain = 64,
                         std::size_t min_per_thread = 512) {
  parallelForBalancedWith(
      n, threads, [] { return 0; }, [&f](int&, std::size_t i) { f(i); }, grain, min_per_thread);
}

/// parallelForBalanced where each thread keeps state of its own (a cache, scratch buffers):
/// make() is called once on each thread that runs, f(state, i) for each of its items.
template <typename Make, typename F>
void parallelForBalancedWith(std::size_t n, unsigned threads, Make&& make, F&& f, std::size_t grain,
                             std::size_t min_per_thread) {
  const std::size_t t = std::max<std::size_t>(
      1, std::min<std::size_t>(threads, n / std::max<std::size_t>(1, min_per_thread)));
  grain = std::max<std::size_t>(1, grain);
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    auto state = make();
    for (;;) {
      const std::size_t a = next.fetch_add(grain, std::memory_order_relaxed);
      if (a >= n) return;
      const std::size_t b = std::min(n, a + grain);
      for (std::size_t i = a; i < b; ++i) f(state, i);
    }
  };
  if (t <= 1) {
    if (n > 0) work();
    return;
  }
  WorkerPool::shared().run(static_cast<unsigned>(t - 1), work);
}

}  // namespace octotrav
