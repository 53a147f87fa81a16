// The server's command line on the real program: the domain order (--domain, then
// ROS_DOMAIN_ID, then the configuration, then 0), --log-level and refusals logged at most
// once per reason and interval.
#include <signal.h>

#include <fstream>
#include <sstream>

#include "DdsTestSupport.h"

namespace octotrav::test {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t countOf(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos;
       at = text.find(needle, at + 1)) {
    ++n;
  }
  return n;
}

std::unique_ptr<client::Client> clientIn(uint32_t domain) {
  ServerProcess::useLoopbackConfig();
  client::ClientOptions o;
  o.domain = domain;
  o.timeout_s = kCallTimeoutS;
  return std::make_unique<client::Client>(o);
}

TEST(DdsCommandLine, RosDomainIdChoosesTheDomainWithoutTheOption) {
  TempDir dir;
  ServerProcess server({{}, {"ROS_DOMAIN_ID=" + std::to_string(kDomainFromRosDomainId)}},
                       dir.file("server.log"));
  auto c = clientIn(kDomainFromRosDomainId);
  ASSERT_TRUE(c->waitForServer(kCallTimeoutS)) << readFile(dir.file("server.log"));
  EXPECT_EQ(c->stats().revision, 0u);
  EXPECT_EQ(server.stop(SIGTERM), 0);
  EXPECT_NE(readFile(dir.file("server.log"))
                .find("domain " + std::to_string(kDomainFromRosDomainId) + " (ROS_DOMAIN_ID)"),
            std::string::npos)
      << readFile(dir.file("server.log"));
}

TEST(DdsCommandLine, TheOptionWinsOverRosDomainId) {
  TempDir dir;
  ServerProcess server({{"--domain=" + std::to_string(kDomainOptionOverEnv)},
                        {"ROS_DOMAIN_ID=" + std::to_string(kDomainOptionOverEnvDecoy)}},
                       dir.file("server.log"));
  auto c = clientIn(kDomainOptionOverEnv);
  ASSERT_TRUE(c->waitForServer(kCallTimeoutS)) << readFile(dir.file("server.log"));
  EXPECT_EQ(c->stats().revision, 0u);
  // Nobody answers in the environment's domain.
  auto decoy = clientIn(kDomainOptionOverEnvDecoy);
  EXPECT_FALSE(decoy->waitForServer(1.0));
  EXPECT_EQ(server.stop(SIGTERM), 0);
  EXPECT_NE(readFile(dir.file("server.log")).find("(--domain)"), std::string::npos);
}

TEST(DdsCommandLine, ABadRosDomainIdIsRefusedWhenConsulted) {
  TempDir dir;
  ServerProcess bad({{}, {"ROS_DOMAIN_ID=many"}}, dir.file("bad.log"));
  EXPECT_EQ(bad.wait(kCallTimeoutS), 2);
  EXPECT_NE(readFile(dir.file("bad.log")).find("ROS_DOMAIN_ID 'many'"), std::string::npos)
      << readFile(dir.file("bad.log"));
  // With --domain the environment is not consulted at all.
  ServerProcess fine({{"--domain", std::to_string(kDomainEnvNotConsulted)}, {"ROS_DOMAIN_ID=many"}},
                     dir.file("fine.log"));
  auto c = clientIn(kDomainEnvNotConsulted);
  EXPECT_TRUE(c->waitForServer(kCallTimeoutS)) << readFile(dir.file("fine.log"));
  EXPECT_EQ(fine.stop(SIGTERM), 0);
}

/// Publishes `n` poses with a quaternion that is not unit length, each once the one before it
/// is counted as refused (the pose topic keeps the last samples only, a burst would lose some).
void publishBadPoses(client::Client& c, int n) {
  client::Pose bad;
  bad.qw = 0.5;
  for (int i = 1; i <= n; ++i) {
    c.publishPose(bad, 1.0 + i);
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(kCallTimeoutS);
    auto stats = c.stats();
    while (stats.refused["bad_quaternion"] < static_cast<uint64_t>(i) &&
           std::chrono::steady_clock::now() < deadline) {
      stats = c.stats();
    }
    ASSERT_EQ(stats.refused["bad_quaternion"], static_cast<uint64_t>(i));
  }
}

TEST(DdsCommandLine, RefusalsAreLoggedOncePerReasonAndInterval) {
  LiveServer s(kDomainLogLevels);
  publishBadPoses(*s.client, 20);
  EXPECT_EQ(s.server->stop(SIGTERM), 0);
  const std::string log = readFile(s.dir.file("server.log"));
  EXPECT_NE(log.find("octotrav-server: info: ready (revision 0"), std::string::npos) << log;
  // Twenty refusals in well under the interval: one line, and the rest counted at shutdown.
  EXPECT_EQ(countOf(log, "warn: refused (bad_quaternion)"), 1u) << log;
  EXPECT_NE(log.find("warn: 19 more bad_quaternion refusals not logged"), std::string::npos) << log;
  EXPECT_NE(log.find("info: stopping on SIGTERM"), std::string::npos) << log;
}

TEST(DdsCommandLine, LogLevelErrorKeepsTheServerQuiet) {
  LiveServer s(kDomainLogQuiet, {"--log-level=error"});
  publishBadPoses(*s.client, 3);
  EXPECT_EQ(s.server->stop(SIGTERM), 0);
  const std::string log = readFile(s.dir.file("server.log"));
  EXPECT_EQ(log, "");
}

TEST(DdsCommandLine, LogLevelDebugShowsTheSettings) {
  TempDir dir;
  ServerProcess server(
      {{"--log-level", "debug", "--domain", std::to_string(kDomainLogDebug), "--refresh-every=7"},
       {}},
      dir.file("server.log"));
  auto c = clientIn(kDomainLogDebug);
  ASSERT_TRUE(c->waitForServer(kCallTimeoutS));
  EXPECT_EQ(server.stop(SIGTERM), 0);
  const std::string log = readFile(dir.file("server.log"));
  EXPECT_NE(log.find("octotrav-server: debug: robot "), std::string::npos) << log;
  EXPECT_NE(log.find("refresh_every: 7"), std::string::npos) << log;
}

}  // namespace
}  // namespace octotrav::test
