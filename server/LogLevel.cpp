#include "server/LogLevel.h"

namespace octotrav::server {

namespace {
constexpr const char* kNames[] = {"error", "warn", "info", "debug"};
}  // namespace

std::optional<LogLevel> parseLogLevel(const std::string& name) {
  for (int i = 0; i < 4; ++i) {
    if (name == kNames[i]) return static_cast<LogLevel>(i);
  }
  return std::nullopt;
}

const char* logLevelName(LogLevel level) { return kNames[static_cast<int>(level)]; }

}  // namespace octotrav::server
