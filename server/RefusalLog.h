#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>

#include "server/Logger.h"

namespace octotrav::server {

/// The server's refusals as warnings, at most one line per reason in each interval: a sensor
/// sending bad samples at 10 Hz gives a line now and then with how many were refused since,
/// not a line per sample. Every refusal is still counted in the status (InputCounters).
class RefusalLog {
 public:
  using Clock = std::chrono::steady_clock;

  explicit RefusalLog(Logger& log, Clock::duration interval = std::chrono::seconds(10))
      : log_(log), interval_(interval) {}

  /// One refusal: a line when the reason had none in the last interval (with the refusals of
  /// that reason not logged since its last line), otherwise only counted. Thread-safe.
  void refused(const std::string& reason, const std::string& message, Clock::time_point now);
  void refused(const std::string& reason, const std::string& message) {
    refused(reason, message, Clock::now());
  }
  /// A line for each reason with refusals not logged yet (at shutdown).
  void flush();

 private:
  struct Reason {
    Clock::time_point last_line;
    uint64_t not_logged = 0;
  };
  Logger& log_;
  Clock::duration interval_;
  std::mutex mutex_;
  std::map<std::string, Reason> reasons_;  // guarded by mutex_
};

}  // namespace octotrav::server
