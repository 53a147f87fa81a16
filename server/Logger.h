#pragma once

#include <cstdio>
#include <mutex>
#include <string>

#include "server/LogLevel.h"

namespace octotrav::server {

/// The server's log: one line a message, "octotrav-server: <level>: <message>", written whole
/// (lines of different threads never mix); messages above the chosen level are dropped.
class Logger {
 public:
  explicit Logger(LogLevel level, std::FILE* out = stderr) : level_(level), out_(out) {}

  bool enabled(LogLevel level) const { return level <= level_; }
  void log(LogLevel level, const std::string& message);
  void error(const std::string& message) { log(LogLevel::kError, message); }
  void warn(const std::string& message) { log(LogLevel::kWarn, message); }
  void info(const std::string& message) { log(LogLevel::kInfo, message); }
  void debug(const std::string& message) { log(LogLevel::kDebug, message); }

 private:
  LogLevel level_;
  std::FILE* out_;
  std::mutex mutex_;
};

}  // namespace octotrav::server
