#pragma once

#include <cstdint>
#include <mutex>

namespace octotrav::server {

/// How many threads a scan's insertion and update take when the server chooses (`--threads
/// auto`): one while one thread keeps up with the scans with room to spare, so that the other
/// core answers queries at once; all of them when one thread would be busy for more than half the
/// time between scans (a finer map, a faster sensor, a replay at full speed). The answers do not
/// depend on the count, only the time a scan takes and the time a query waits for a core.
///
/// The decision uses the running means of the time between scans and of the time a scan takes
/// (on one thread; a scan on more counts as kSpeedup times its time; the first scan's time is left
/// out), with hysteresis: back to one thread only below 35% of the time between scans. A scan
/// before anything is known takes one thread. Thread-safe.
class ScanThreadPolicy {
 public:
  /// The two-thread speedup of a scan's insertion and update, as measured (benchmarks/README.md,
  /// "Measurements behind choices in the code").
  static constexpr double kSpeedup = 1.8;
  /// One thread's share of the time between scans above which a scan takes every thread, and
  /// below which it goes back to one.
  static constexpr double kUpShare = 0.5;
  static constexpr double kDownShare = 0.35;

  /// @param max_threads threads when one does not keep up (at least 1)
  explicit ScanThreadPolicy(unsigned max_threads);

  /// The threads for a scan that arrived at arrival_ns (a steady clock).
  unsigned threadsFor(int64_t arrival_ns);
  /// A scan took busy_ns on `threads` threads.
  void finished(unsigned threads, int64_t busy_ns);

  /// The running means [ns] (0 until known): the time between scans and one thread's time.
  double periodNs() const;
  double oneThreadNs() const;

 private:
  const unsigned max_threads_;
  mutable std::mutex mutex_;
  unsigned current_ = 1;
  int64_t last_arrival_ns_ = 0;
  bool have_arrival_ = false;
  bool first_skipped_ = false;  // the first scan's time is no measure of the others'
  double period_ns_ = 0.0;      // running mean of the time between scans
  double one_ns_ = 0.0;         // running mean of a scan's time on one thread
};

}  // namespace octotrav::server
