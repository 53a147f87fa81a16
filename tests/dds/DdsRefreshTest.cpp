// The real server with --refresh-every and --refresh-idle-ms over DDS: scores arrive on
// MapUpdate with the Nth scan or after idle input, and saves hold current scores.
#include <gtest/gtest.h>
#include <octomap/Pointcloud.h>
#include <octomap/math/Pose6D.h>
#include <signal.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "DdsTestSupport.h"
#include "octree_trav/TraversabilityMap.h"
#include "octree_trav/robot/RobotConfig.h"

namespace octotrav::test {
namespace {

/// Floor patch i: x in [-1.5 + 0.5 i, -0.5 + 0.5 i], y in [-1, 1], z = 0, seen from
/// sensorAboveOrigin(): each scan brings new ground.
std::vector<float> patch(int i) { return boxTopScan(-1.5 + 0.5 * i, -0.5 + 0.5 * i, -1, 1, 0.0); }

/// The centre of patch i on the floor.
client::Point patchCentre(int i) { return {-1.0 + 0.5 * i, 0.0, 0.0}; }

bool anyScored(const client::MapUpdate& u) {
  for (const auto& v : u.voxels) {
    if (v.found && std::isfinite(v.t)) return true;
  }
  return false;
}

/// The map the server would hold refreshing after every scan, built here from the same scans.
std::unique_ptr<TraversabilityMap> referenceMap(int scans) {
  auto params = robot::loadRobotConfig(robot::defaultRobotConfigPath());
  EXPECT_TRUE(params) << params.status().message();
  auto map = std::make_unique<TraversabilityMap>(params.value());
  const client::Pose s = sensorAboveOrigin();
  const octomap::pose6d T_W_S(
      octomap::point3d(static_cast<float>(s.x), static_cast<float>(s.y), static_cast<float>(s.z)),
      octomath::Quaternion(static_cast<float>(s.qw), static_cast<float>(s.qx),
                           static_cast<float>(s.qy), static_cast<float>(s.qz)));
  for (int i = 0; i < scans; ++i) {
    const std::vector<float> xyz = patch(i);
    octomap::Pointcloud cloud;
    for (std::size_t k = 0; k + 2 < xyz.size(); k += 3)
      cloud.push_back(xyz[k], xyz[k + 1], xyz[k + 2]);
    EXPECT_TRUE(map->insertScan(cloud, T_W_S));
  }
  return map;
}

/// Every surface voxel of `file` scored as in `reference` (and the same set of them).
void expectSameScores(const std::string& file, const TraversabilityMap& reference) {
  auto loaded = TraversabilityMap::load(file, reference.params());
  ASSERT_TRUE(loaded) << loaded.status().message();
  std::size_t surface = 0, scored = 0;
  reference.index().forEach([&](const IndexedVoxel& want) {
    if (!want.surface()) return;
    ++surface;
    if (want.t_q != TravOcTreeNode::kNoScore) ++scored;
    const IndexedVoxel* got = loaded.value()->index().find(want.key());
    ASSERT_NE(got, nullptr);
    EXPECT_TRUE(got->surface());
    EXPECT_EQ(got->t_q, want.t_q);
    EXPECT_EQ(got->sigma2, want.sigma2);
  });
  std::size_t loaded_surface = 0;
  loaded.value()->index().forEach([&](const IndexedVoxel& v) { loaded_surface += v.surface(); });
  EXPECT_EQ(loaded_surface, surface);
  EXPECT_GT(scored, 1000u);
}

TEST(DdsRefresh, EveryFifthScanBringsTheScores) {
  LiveServer s(kDomainRefreshEvery, {"--refresh-every", "5", "--refresh-idle-ms", "0"});
  auto& c = *s.client;
  c.stats();  // the server has seen this client's update reader
  for (int i = 0; i < 4; ++i) {
    c.publishScan(patch(i), sensorAboveOrigin(), 1.0 + i);
    auto u = c.nextUpdate(kCallTimeoutS);
    ASSERT_TRUE(u.has_value()) << "scan " << i;
    EXPECT_EQ(u->revision, static_cast<uint64_t>(i + 1));
    EXPECT_FALSE(anyScored(*u)) << "scan " << i;
    // The new ground is in the map, its score not yet.
    const auto v = c.queryPoints({patchCentre(i)}).front();
    EXPECT_TRUE(v.found) << "scan " << i;
    EXPECT_TRUE(std::isnan(v.t)) << "scan " << i;
    EXPECT_EQ(v.state, client::State::kUnknown);
  }
  // With the idle refresh off nothing else comes.
  EXPECT_FALSE(c.nextUpdate(0.5).has_value());
  c.publishScan(patch(4), sensorAboveOrigin(), 5.0);
  auto fifth = c.nextUpdate(kCallTimeoutS);
  ASSERT_TRUE(fifth.has_value());
  EXPECT_EQ(fifth->revision, 5u);
  EXPECT_TRUE(anyScored(*fifth));
  for (int i = 1; i < 4; ++i) {
    const auto v = c.queryPoints({patchCentre(i)}).front();
    EXPECT_TRUE(std::isfinite(v.t)) << "patch " << i;
    EXPECT_EQ(v.state, client::State::kTraversable) << "patch " << i;
  }
}

TEST(DdsRefresh, AfterIdleInputAScansScoresArrive) {
  LiveServer s(kDomainRefreshIdle, {"--refresh-every", "5", "--refresh-idle-ms", "300"});
  auto& c = *s.client;
  c.stats();
  const auto published = std::chrono::steady_clock::now();
  c.publishScan(patch(2), sensorAboveOrigin(), 1.0);
  auto scan = c.nextUpdate(kCallTimeoutS);
  ASSERT_TRUE(scan.has_value());
  EXPECT_EQ(scan->revision, 1u);
  EXPECT_FALSE(anyScored(*scan));
  auto refresh = c.nextUpdate(kCallTimeoutS);
  ASSERT_TRUE(refresh.has_value());
  // Counted from the end of the insertion, which is after the publication.
  EXPECT_GE(std::chrono::steady_clock::now() - published, std::chrono::milliseconds(300));
  EXPECT_EQ(refresh->revision, 2u);
  EXPECT_TRUE(anyScored(*refresh));
  const auto v = c.queryPoints({patchCentre(2)}).front();
  EXPECT_TRUE(std::isfinite(v.t));
  EXPECT_EQ(v.state, client::State::kTraversable);
  EXPECT_EQ(c.stats().revision, 2u);
}

TEST(DdsRefresh, SavesWithPendingScansHoldTheScoresOfARefreshAfterEveryScan) {
  LiveServer s(kDomainRefreshSave, {"--refresh-every", "5", "--refresh-idle-ms", "0"});
  auto& c = *s.client;
  c.stats();
  for (int i = 0; i < 3; ++i) {
    c.publishScan(patch(i), sensorAboveOrigin(), 1.0 + i);
    ASSERT_TRUE(c.nextUpdate(kCallTimeoutS).has_value());
  }
  const std::string path = s.dir.file("pending.ot");
  EXPECT_EQ(c.save(path), path);
  // The save folded the scans in first, as a change of its own, published.
  auto refresh = c.nextUpdate(kCallTimeoutS);
  ASSERT_TRUE(refresh.has_value());
  EXPECT_EQ(refresh->revision, 4u);
  EXPECT_TRUE(anyScored(*refresh));
  EXPECT_EQ(c.lastRevision(), 4u);
  expectSameScores(path, *referenceMap(3));
}

TEST(DdsRefresh, TheSaveOnShutdownFoldsPendingScansIn) {
  TempDir dir;
  const std::string map = dir.file("on_exit.ot");
  LiveServer s(kDomainRefreshShutdown,
               {"--refresh-every", "5", "--refresh-idle-ms", "0", "--save-to", map});
  auto& c = *s.client;
  for (int i = 0; i < 2; ++i) {
    c.publishScan(patch(i), sensorAboveOrigin(), 1.0 + i);
    s.waitForRevision(static_cast<uint64_t>(i + 1));
  }
  EXPECT_EQ(s.server->stop(SIGTERM), 0);
  expectSameScores(map, *referenceMap(2));
}

TEST(DdsRefresh, ZeroScansBetweenUpdatesIsRefusedAtStart) {
  TempDir dir;
  ServerProcess server(kDomainRefreshZero, {"--refresh-every", "0"}, dir.file("server.log"));
  EXPECT_EQ(server.wait(20.0), 2);
  std::ifstream log(dir.file("server.log"));
  const std::string message((std::istreambuf_iterator<char>(log)),
                            std::istreambuf_iterator<char>());
  EXPECT_NE(message.find("--refresh-every 0"), std::string::npos) << message;
}

}  // namespace
}  // namespace octotrav::test
