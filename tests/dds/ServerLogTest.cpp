// The server's log: levels, and refusals at most once per reason and interval.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "server/Logger.h"
#include "server/RefusalLog.h"

namespace octotrav::server {
namespace {

/// A log written to memory.
class CapturedLog {
 public:
  CapturedLog() : out_(open_memstream(&buffer_, &size_)) {}
  ~CapturedLog() {
    std::fclose(out_);
    std::free(buffer_);
  }
  std::FILE* file() { return out_; }
  std::string text() {
    std::fflush(out_);
    return std::string(buffer_, size_);
  }

 private:
  char* buffer_ = nullptr;
  std::size_t size_ = 0;
  std::FILE* out_;
};

TEST(ServerLog, LevelsNamedAndParsed) {
  for (LogLevel l : {LogLevel::kError, LogLevel::kWarn, LogLevel::kInfo, LogLevel::kDebug}) {
    EXPECT_EQ(parseLogLevel(logLevelName(l)), l);
  }
  EXPECT_FALSE(parseLogLevel("loud"));
  EXPECT_FALSE(parseLogLevel("INFO"));
  EXPECT_FALSE(parseLogLevel(""));
}

TEST(ServerLog, MessagesAboveTheLevelAreDropped) {
  CapturedLog out;
  Logger log(LogLevel::kWarn, out.file());
  log.debug("d");
  log.info("i");
  log.warn("w");
  log.error("e");
  EXPECT_EQ(out.text(), "octotrav-server: warn: w\noctotrav-server: error: e\n");
  EXPECT_TRUE(log.enabled(LogLevel::kError));
  EXPECT_FALSE(log.enabled(LogLevel::kInfo));
}

TEST(ServerLog, RefusalsAreLoggedOncePerReasonAndInterval) {
  CapturedLog out;
  Logger log(LogLevel::kInfo, out.file());
  RefusalLog refusals(log, std::chrono::seconds(10));
  const RefusalLog::Clock::time_point t0{};
  refusals.refused("bad_quaternion", "pose: quaternion is not unit length", t0);
  for (int i = 1; i <= 5; ++i) {
    refusals.refused("bad_quaternion", "again", t0 + std::chrono::seconds(i));
  }
  // Another reason has its own interval.
  refusals.refused("nonfinite_point", "scan: point 3 is not finite", t0 + std::chrono::seconds(2));
  EXPECT_EQ(out.text(),
            "octotrav-server: warn: refused (bad_quaternion): pose: quaternion is not unit "
            "length\n"
            "octotrav-server: warn: refused (nonfinite_point): scan: point 3 is not finite\n");
  // After the interval the next one is logged with the count of those that were not.
  refusals.refused("bad_quaternion", "later", t0 + std::chrono::seconds(10));
  EXPECT_NE(out.text().find("refused (bad_quaternion): later [and 5 more bad_quaternion refusals "
                            "before it]\n"),
            std::string::npos)
      << out.text();
  refusals.refused("bad_quaternion", "soon after", t0 + std::chrono::seconds(11));
  refusals.flush();
  EXPECT_NE(out.text().find("warn: 1 more bad_quaternion refusals not logged\n"), std::string::npos)
      << out.text();
  const std::string before = out.text();
  refusals.flush();
  EXPECT_EQ(out.text(), before) << "nothing left to report";
}

}  // namespace
}  // namespace octotrav::server
