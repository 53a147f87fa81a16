#pragma once

#include <optional>
#include <string>

namespace octotrav::server {

/// How much the server says on stderr (--log-level): each level includes those before it.
enum class LogLevel { kError = 0, kWarn = 1, kInfo = 2, kDebug = 3 };

/// "error", "warn", "info" or "debug"; none for anything else.
std::optional<LogLevel> parseLogLevel(const std::string& name);
const char* logLevelName(LogLevel level);

}  // namespace octotrav::server
