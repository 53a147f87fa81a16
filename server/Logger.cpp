#include "server/Logger.h"

namespace octotrav::server {

void Logger::log(LogLevel level, const std::string& message) {
  if (!enabled(level)) return;
  const std::string line = "octotrav-server: " + std::string(logLevelName(level)) + ": " + message;
  std::lock_guard<std::mutex> lock(mutex_);
  std::fprintf(out_, "%s\n", line.c_str());
  std::fflush(out_);
}

}  // namespace octotrav::server
