#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace octotrav {

/// Helper threads kept for the library's parallel loops, shared by every map of the process.
/// A scan runs several parallel loops (the ray casting, the tree's batch, the dirty collection,
/// the estimates); starting a thread for each cost a clone, a fresh stack and fresh
/// thread-local scratch every time.
///
/// run() never waits for a helper to become free: a helper busy with another caller's loop (the
/// server's request thread and its ingestion thread both use it), or a loop nested in a loop,
/// simply does not join, and the caller does the work alone. So a task must take its work from
/// a shared counter and be able to do all of it on one thread.
class WorkerPool {
 public:
  /// The process's pool. Never destroyed (static destruction may still free nodes and run
  /// loops), its idle helpers blocked until the process ends.
  static WorkerPool& shared();

  /// Runs `task` on the calling thread and on up to `helpers` helper threads that are idle now
  /// (started on first need); returns once every thread that took it has returned from it.
  void run(unsigned helpers, const std::function<void()>& task);

  /// Helper threads started so far.
  std::size_t helperCount() const;
  /// Jobs that helpers may still take (0 whenever no run() is in progress).
  std::size_t openJobs() const;

  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

 private:
  WorkerPool() = default;
  ~WorkerPool() = default;

  struct Job {
    const std::function<void()>* task;
    unsigned open;     // helpers that may still take it
    unsigned running;  // helpers inside it
  };
  void helperLoop();

  // A generous cap: a machine's cores, not a caller's whim, bound what helps.
  static constexpr unsigned kMaxHelpers = 64;

  // How long a helper that ran out of jobs waits for the next one before it sleeps.
  static constexpr std::chrono::microseconds kAwake{200};
  mutable std::mutex mutex_;
  std::atomic<unsigned> posted_{0};  // jobs posted so far (wraps)
  std::condition_variable work_;     // a job was posted
  std::condition_variable done_;     // a helper left a job
  std::vector<Job*> jobs_;           // jobs with open > 0
  std::vector<std::thread> helpers_;
  unsigned idle_ = 0;
};

}  // namespace octotrav
