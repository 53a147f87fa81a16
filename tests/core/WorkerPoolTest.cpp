#include "octree_trav/WorkerPool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <numeric>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "octree_trav/ParallelFor.h"

namespace octotrav {
namespace {

using Clock = std::chrono::steady_clock;

TEST(WorkerPool, NoHelperRunsTheTaskOnTheCallingThread) {
  std::thread::id ran_on;
  int calls = 0;
  WorkerPool::shared().run(0, [&] {
    ran_on = std::this_thread::get_id();
    ++calls;
  });
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(ran_on, std::this_thread::get_id());
}

TEST(WorkerPool, AnIdleHelperJoinsTheTask) {
  // The task waits (bounded) until a second thread is inside it: only a helper can be.
  std::mutex m;
  std::set<std::thread::id> inside;
  std::atomic<int> entered{0};
  WorkerPool::shared().run(1, [&] {
    {
      std::lock_guard<std::mutex> lock(m);
      inside.insert(std::this_thread::get_id());
    }
    ++entered;
    const auto until = Clock::now() + std::chrono::seconds(10);
    while (entered.load() < 2 && Clock::now() < until) std::this_thread::yield();
  });
  EXPECT_EQ(inside.size(), 2u);
  EXPECT_GE(WorkerPool::shared().helperCount(), 1u);
}

TEST(WorkerPool, EveryItemOnceWhateverJoins) {
  for (unsigned threads : {1u, 2u, 3u, 8u}) {
    for (std::size_t n : {0u, 1u, 511u, 512u, 1025u, 20000u}) {
      std::vector<int> hits(n, 0);
      parallelFor(
          n, threads, [&](std::size_t i) { ++hits[i]; }, 1);
      EXPECT_EQ(std::count(hits.begin(), hits.end(), 1), static_cast<long>(n))
          << threads << " " << n;
      std::vector<int> balanced(n, 0);
      parallelForBalanced(
          n, threads, [&](std::size_t i) { ++balanced[i]; }, 7, 1);
      EXPECT_EQ(std::count(balanced.begin(), balanced.end(), 1), static_cast<long>(n))
          << threads << " " << n;
    }
  }
}

TEST(WorkerPool, AnExceptionInTheCallersShareLeavesThePoolUsable) {
  const std::thread::id caller = std::this_thread::get_id();
  for (int round = 0; round < 20; ++round) {
    EXPECT_THROW(WorkerPool::shared().run(1,
                                          [&] {
                                            if (std::this_thread::get_id() == caller) {
                                              throw std::runtime_error("caller's share failed");
                                            }
                                          }),
                 std::runtime_error);
    // The job left the pool with its caller (a helper woken late must not find it), and the
    // next loop runs every item once.
    ASSERT_EQ(WorkerPool::shared().openJobs(), 0u);
    std::vector<int> hits(5000, 0);
    parallelFor(
        hits.size(), 2, [&](std::size_t i) { ++hits[i]; }, 1);
    ASSERT_EQ(std::count(hits.begin(), hits.end(), 1), 5000);
  }
}

TEST(WorkerPool, ConcurrentCallersAndNestedLoopsFinish) {
  // Four callers at once (more than the helpers), each of whose items runs a loop of its own:
  // a caller never waits for a helper that is busy elsewhere, so none of this can deadlock.
  std::vector<std::thread> callers;
  std::vector<long> sums(4, 0);
  for (int c = 0; c < 4; ++c) {
    callers.emplace_back([&, c] {
      for (int round = 0; round < 50; ++round) {
        std::vector<long> part(64, 0);
        parallelForBalanced(
            part.size(), 2,
            [&](std::size_t i) {
              std::vector<long> inner(600, 0);
              parallelFor(
                  inner.size(), 2, [&](std::size_t j) { inner[j] = long(j); }, 1);
              part[i] = std::accumulate(inner.begin(), inner.end(), 0L);
            },
            1, 1);
        sums[c] += std::accumulate(part.begin(), part.end(), 0L);
      }
    });
  }
  for (auto& t : callers) t.join();
  const long per_round = 64L * (599L * 600L / 2);
  for (long s : sums) EXPECT_EQ(s, 50 * per_round);
}

}  // namespace
}  // namespace octotrav
