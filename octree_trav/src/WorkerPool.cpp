#include "octree_trav/WorkerPool.h"

#include <algorithm>

namespace octotrav {

WorkerPool& WorkerPool::shared() {
  static WorkerPool* pool = new WorkerPool;
  return *pool;
}

std::size_t WorkerPool::helperCount() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return helpers_.size();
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
    if (job.open > 0) jobs_.push_back(&job);
  }
  if (job.open > 1) {
    work_.notify_all();
  } else if (job.open == 1) {
    work_.notify_one();
  }
  task();
  std::unique_lock<std::mutex> lock(mutex_);
  // No helper may take the job from now on; the ones inside it are waited for.
  jobs_.erase(std::remove(jobs_.begin(), jobs_.end(), &job), jobs_.end());
  job.open = 0;
  done_.wait(lock, [&job] { return job.running == 0; });
}

void WorkerPool::helperLoop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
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
