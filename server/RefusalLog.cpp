#include "server/RefusalLog.h"

namespace octotrav::server {

void RefusalLog::refused(const std::string& reason, const std::string& message,
                         Clock::time_point now) {
  uint64_t not_logged = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto [it, first] = reasons_.try_emplace(reason);
    Reason& r = it->second;
    if (!first && now - r.last_line < interval_) {
      ++r.not_logged;
      return;
    }
    r.last_line = now;
    not_logged = r.not_logged;
    r.not_logged = 0;
  }
  std::string line = "refused (" + reason + "): " + message;
  if (not_logged > 0) {
    line += " [and " + std::to_string(not_logged) + " more " + reason + " refusals before it]";
  }
  log_.warn(line);
}

void RefusalLog::flush() {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& [reason, r] : reasons_) {
    if (r.not_logged == 0) continue;
    log_.warn(std::to_string(r.not_logged) + " more " + reason + " refusals not logged");
    r.not_logged = 0;
  }
}

}  // namespace octotrav::server
