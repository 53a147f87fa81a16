// The progress line of `octotrav build`: scan i/N and the phase on a terminal, nothing when
// stderr is a pipe or a file.
#include <gtest/gtest.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>

#include "CliTestSupport.h"

namespace octotrav::cli_test {
namespace {

/// Runs octotrav with stderr on a pseudo terminal (stdout to /dev/null); returns what the
/// terminal got.
std::string stderrOnTerminal(const std::vector<std::string>& args, int& exit_code) {
  std::vector<std::string> argv_s = {OCTOTRAV_CLI_BINARY};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : argv_s) argv.push_back(s.data());
  argv.push_back(nullptr);
  int terminal = -1;
  const pid_t pid = forkpty(&terminal, nullptr, nullptr, nullptr);
  if (pid < 0) {
    ADD_FAILURE() << "forkpty failed";
    return "";
  }
  if (pid == 0) {
    // The terminal is stdin, stdout and stderr now: keep it on stderr alone.
    freopen("/dev/null", "w", stdout);
    execv(argv[0], argv.data());
    _exit(127);
  }
  std::string text;
  char buf[4096];
  for (;;) {
    const ssize_t n = read(terminal, buf, sizeof buf);
    if (n > 0) {
      text.append(buf, static_cast<std::size_t>(n));
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      break;  // EIO once the program has ended and closed its side
    }
  }
  close(terminal);
  int status = 0;
  waitpid(pid, &status, 0);
  exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return text;
}

class BuildProgress : public ::testing::Test {
 protected:
  void SetUp() override {
    writePcd(dir_.file("a.pcd"), floorAndWallScene(), PcdData::kBinary, false);
    writePcd(dir_.file("b.pcd"), floorAndWallScene(), PcdData::kBinary, false);
  }
  std::vector<std::string> buildArgs() const {
    return {"build",           "--resolution",     "0.1",
            "--pose",          kScenePose,         "--out",
            dir_.file("m.ot"), dir_.file("a.pcd"), dir_.file("b.pcd")};
  }
  TempDir dir_;
};

TEST_F(BuildProgress, OnATerminalScanOfTotalWithEachPhase) {
  int rc = -1;
  const std::string shown = stderrOnTerminal(buildArgs(), rc);
  ASSERT_EQ(rc, 0) << shown;
  EXPECT_NE(shown.find("scan 1/2 inserting: " + dir_.file("a.pcd")), std::string::npos) << shown;
  EXPECT_NE(shown.find("scan 2/2 inserting: " + dir_.file("b.pcd")), std::string::npos) << shown;
  EXPECT_NE(shown.find("scan 2/2 updating traversability"), std::string::npos) << shown;
  EXPECT_NE(shown.find("scan 2/2 saving " + dir_.file("m.ot")), std::string::npos) << shown;
  // The line is redrawn in place and ended before the summary.
  EXPECT_NE(shown.find("\r\033[K"), std::string::npos);
  EXPECT_NE(shown.find("\nscans: 2"), std::string::npos) << shown;
}

TEST_F(BuildProgress, QuietWhenStderrIsNotATerminal) {
  const RunResult r = runOctotrav(buildArgs());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("scan 1/2"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("saving"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\033'), std::string::npos) << r.err;
  EXPECT_EQ(keyValue(r.err, "scans"), "2");
}

TEST_F(BuildProgress, ABadScanEndsTheLineBeforeItsMessage) {
  writeText(dir_.file("b.pcd"), "not a pcd");
  int rc = -1;
  const std::string shown = stderrOnTerminal(buildArgs(), rc);
  EXPECT_EQ(rc, 2) << shown;
  EXPECT_NE(shown.find("scan 2/2 inserting"), std::string::npos) << shown;
  EXPECT_NE(shown.find("\noctotrav build: "), std::string::npos) << shown;
  EXPECT_EQ(shown.find("saving"), std::string::npos) << shown;
}

}  // namespace
}  // namespace octotrav::cli_test
