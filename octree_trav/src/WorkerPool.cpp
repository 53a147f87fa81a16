#include "octree_trav/WorkerPool.h"

#include <algorithm>
#include <chrono>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace octotrav {

WorkerPool& WorkerPool::shared() {
  static WorkerPool* pool = new WorkerPool;
  return *pool;
}

std::size_t WorkerPool::helperCount() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return helpers_.size();
}

std::size_t WorkerPool::openJobs() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return jobs_.size();
}

void WorkerPool::run(unsigned helpers, const std::function<void()>& task) {
  helpers = std::min(helpers, kMaxHelpers);
  if (helpers == 0) {
    task();
    return;
  }
  Job job{&task, 0, 0};
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // Enough helpers for this caller alone; another caller's share is not waited for.
    while (helpers_.size() < helpers) {
      helpers_.emplace_back([this] { helperLoop(); });
      ++idle_;
    }
    job.open = std::min(helpers, idle_);
    if (job.open > 0) {
      jobs_.push_back(&job);
      posted_.fetch_add(1, std::memory_order_release);
    }
  }
  if (job.open > 1) {
    work_.notify_all();
  } else if (job.open == 1) {
    work_.notify_one();
  }
  // However the caller's share ends (an exception included), no helper may take the job from
  // then on and the ones inside it are waited for: the job lives on this stack.
  struct Close {
    WorkerPool& pool;
    Job& job;
    ~Close() {
      std::unique_lock<std::mutex> lock(pool.mutex_);
      pool.jobs_.erase(std::remove(pool.jobs_.begin(), pool.jobs_.end(), &job), pool.jobs_.end());
      job.open = 0;
      pool.done_.wait(lock, [this] { return job.running == 0; });
    }
  } close{*this, job};
  task();
}

void WorkerPool::helperLoop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    if (jobs_.empty()) {
      // A scan's parallel loops come close after each other: waiting for the next one awake
      // for a moment spares the wake-up from sleep that each would otherwise start with
      // (benchmarks/README.md, "Measurements behind choices in the code").
      const unsigned seen = posted_.load(std::memory_order_relaxed);
      lock.unlock();
      const auto until = std::chrono::steady_clock::now() + kAwake;
      for (unsigned i = 1; posted_.load(std::memory_order_acquire) == seen; ++i) {
#if defined(__x86_64__) || defined(__i386__)
        _mm_pause();
#endif
        if (i % 64 == 0 && std::chrono::steady_clock::now() >= until) break;
      }
      lock.lock();
    }
    work_.wait(lock, [this] { return !jobs_.empty(); });
    Job* job = jobs_.front();
    --idle_;
    ++job->running;
    if (--job->open == 0) jobs_.erase(jobs_.begin());
    lock.unlock();
    (*job->task)();
    lock.lock();
    ++idle_;
    // The caller may return as soon as this is 0: the job is not touched after.
    if (--job->running == 0) done_.notify_all();
  }
}

}  // namespace octotrav
