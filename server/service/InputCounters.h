#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <utility>

namespace octotrav::server {

/// Thread-safe counts of accepted inputs (with their arrival rates) and of refusals by reason.
class InputCounters {
 public:
  enum Stream { kScan = 0, kPose = 1, kFlippers = 2, kTactile = 3, kStreams = 4 };

  /// Counts one accepted input and updates its rate (exponential average of arrival gaps).
  void accepted(Stream s) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto now = std::chrono::steady_clock::now();
    StreamState& st = streams_[s];
    if (st.count > 0) {
      const double gap = std::chrono::duration<double>(now - st.last).count();
      st.mean_gap_s = st.count == 1 ? gap : 0.8 * st.mean_gap_s + 0.2 * gap;
    }
    st.last = now;
    ++st.count;
  }
  /// Told of every refusal after it is counted (the server's log).
  using RefusalListener =
      std::function<void(const std::string& reason, const std::string& message)>;

  /// Counts one refusal and remembers its message as the last error.
  void refused(const std::string& reason, const std::string& message, uint64_t n = 1) {
    RefusalListener listener;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      refused_[reason] += n;
      last_error_ = message;
      listener = listener_;
    }
    // Outside the lock: a listener may be slow (it writes a line) or read the counts.
    if (listener) listener(reason, message);
  }
  /// Replaces the refusal listener (empty: none).
  void setRefusalListener(RefusalListener listener) {
    std::lock_guard<std::mutex> lock(mutex_);
    listener_ = std::move(listener);
  }
  uint64_t count(Stream s) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return streams_[s].count;
  }
  double rateHz(Stream s) const {
    std::lock_guard<std::mutex> lock(mutex_);
    const StreamState& st = streams_[s];
    return st.count > 1 && st.mean_gap_s > 0 ? 1.0 / st.mean_gap_s : 0.0;
  }
  std::map<std::string, uint64_t> refusedByReason() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return refused_;
  }
  std::string lastError() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_error_;
  }

 private:
  struct StreamState {
    uint64_t count = 0;
    std::chrono::steady_clock::time_point last;
    double mean_gap_s = 0;
  };
  mutable std::mutex mutex_;
  StreamState streams_[kStreams];
  std::map<std::string, uint64_t> refused_;
  std::string last_error_;
  RefusalListener listener_;
};

}  // namespace octotrav::server
