// The server's traversability refresh without DDS: the update every N scans on both copies of
// the map, the refresh as a change of its own, the idle refresh, saves that fold pending scans
// in first, and load and clear leaving nothing pending.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>
#include <vector>

#include "FloorPatchScan.h"
#include "octree_trav/RobotParams.h"
#include "server/service/MapService.h"

namespace octotrav::server {
namespace {

using test::floorPatch;

MapServiceConfig everyFive(unsigned idle_ms = 0) {
  MapServiceConfig c;
  c.refresh_every = 5;
  c.refresh_idle_ms = idle_ms;
  return c;
}

/// Whether any voxel of the change has a score.
bool anyScored(const MapChange& c) {
  for (const auto& v : c.changed) {
    if (v.found && std::isfinite(v.t)) return true;
  }
  return false;
}

TEST(MapServiceRefresh, ZeroScansBetweenUpdatesIsRefused) {
  MapServiceConfig c;
  c.refresh_every = 0;
  EXPECT_THROW(MapService(RobotParams(), c), std::invalid_argument);
}

TEST(MapServiceRefresh, BothCopiesUpdateOnTheFifthScan) {
  MapService service(RobotParams(), everyFive());
  for (int i = 0; i < 4; ++i) {
    auto r = service.insertScan(floorPatch(-1.5 + 0.5 * i, i));
    ASSERT_TRUE(r) << r.status().message();
    EXPECT_FALSE(anyScored(r.value())) << "scan " << i;
    // The copies take turns as the one read: each must count the same.
    EXPECT_EQ(service.pendingScans(), static_cast<unsigned>(i + 1));
  }
  auto ground = service.queryPoints({{-0.5, 0.0, 0.0}});
  ASSERT_TRUE(ground);
  EXPECT_TRUE(ground->voxels[0].found);
  EXPECT_TRUE(std::isnan(ground->voxels[0].t));  // in the map, not yet scored
  auto fifth = service.insertScan(floorPatch(0.5, 4));
  ASSERT_TRUE(fifth);
  EXPECT_TRUE(anyScored(fifth.value()));
  EXPECT_EQ(service.pendingScans(), 0u);
  ground = service.queryPoints({{-0.5, 0.0, 0.0}});
  EXPECT_TRUE(std::isfinite(ground->voxels[0].t));
  // Both copies updated: the next change is applied to the other copy first.
  ASSERT_TRUE(service.insertScan(floorPatch(0.5, 5)));
  EXPECT_EQ(service.pendingScans(), 1u);
  ground = service.queryPoints({{-0.5, 0.0, 0.0}});
  EXPECT_TRUE(std::isfinite(ground->voxels[0].t));
}

TEST(MapServiceRefresh, ARefreshIsAChangeOfItsOwnWithTheScoresItGave) {
  MapService service(RobotParams(), everyFive());
  ASSERT_TRUE(service.insertScan(floorPatch(-0.5, 1.0)));
  const uint64_t rev = service.revision();
  auto r = service.refreshPending();
  ASSERT_TRUE(r) << r.status().message();
  ASSERT_TRUE(r.value().has_value());
  EXPECT_EQ(r.value()->revision, rev + 1);
  EXPECT_GT(r.value()->changed.size(), 100u);
  for (const auto& v : r.value()->changed) EXPECT_TRUE(std::isfinite(v.t));
  EXPECT_EQ(service.pendingScans(), 0u);
  // Nothing pending: no change, no revision.
  auto again = service.refreshPending();
  ASSERT_TRUE(again);
  EXPECT_FALSE(again.value().has_value());
  EXPECT_EQ(service.revision(), rev + 1);
}

TEST(MapServiceRefresh, IdleInputFoldsPendingScansInThroughTheListener) {
  MapService service(RobotParams(), everyFive(100));
  std::vector<MapChange> heard;
  service.setChangeListener([&](const MapChange& c) { heard.push_back(c); });
  EXPECT_FALSE(service.untilIdleRefresh().has_value());  // nothing pending
  const auto inserted = std::chrono::steady_clock::now();
  auto scan = service.insertScan(floorPatch(-0.5, 1.0));
  ASSERT_TRUE(scan);
  // The scan's own change is heard too, as a call's (its scores are still pending).
  ASSERT_EQ(heard.size(), 1u);
  EXPECT_FALSE(heard[0].by_service);
  EXPECT_EQ(heard[0].revision, scan->revision);
  heard.clear();
  auto until = service.untilIdleRefresh();
  ASSERT_TRUE(until.has_value());
  EXPECT_LE(until->count(), 100);
  // Before the idle time nothing happens.
  if (until->count() > 0) {
    EXPECT_TRUE(service.refreshIfIdle().isOk());
    EXPECT_TRUE(heard.empty());
  }
  // Waits for the time the service names, as the input loop does.
  for (until = service.untilIdleRefresh(); until && until->count() > 0;
       until = service.untilIdleRefresh()) {
    std::this_thread::sleep_for(*until);
  }
  EXPECT_GE(std::chrono::steady_clock::now() - inserted, std::chrono::milliseconds(100));
  EXPECT_TRUE(service.refreshIfIdle().isOk());
  ASSERT_EQ(heard.size(), 1u);
  EXPECT_TRUE(heard[0].by_service);
  EXPECT_TRUE(anyScored(heard[0]));
  EXPECT_EQ(heard[0].revision, service.revision());
  EXPECT_EQ(service.pendingScans(), 0u);
  EXPECT_FALSE(service.untilIdleRefresh().has_value());
  EXPECT_TRUE(service.refreshIfIdle().isOk());
  EXPECT_EQ(heard.size(), 1u);
}

TEST(MapServiceRefresh, TheIdleRefreshOffLeavesScansPending) {
  MapService service(RobotParams(), everyFive(0));
  ASSERT_TRUE(service.insertScan(floorPatch(-0.5, 1.0)));
  EXPECT_FALSE(service.untilIdleRefresh().has_value());
  EXPECT_TRUE(service.refreshIfIdle().isOk());
  EXPECT_EQ(service.pendingScans(), 1u);
}

TEST(MapServiceRefresh, ASaveFoldsPendingScansInFirstAndReportsIt) {
  MapService service(RobotParams(), everyFive());
  std::vector<MapChange> heard;
  service.setChangeListener([&](const MapChange& c) {
    if (c.by_service) heard.push_back(c);
  });
  ASSERT_TRUE(service.insertScan(floorPatch(-0.5, 1.0)));
  const uint64_t rev = service.revision();
  const std::string path = ::testing::TempDir() + "octotrav_service_refresh.ot";
  auto saved = service.save(path);
  ASSERT_TRUE(saved) << saved.status().message();
  ASSERT_EQ(heard.size(), 1u);
  EXPECT_EQ(heard[0].revision, rev + 1);
  EXPECT_TRUE(anyScored(heard[0]));
  EXPECT_EQ(service.pendingScans(), 0u);
  // Nothing pending: a second save changes nothing.
  ASSERT_TRUE(service.save(path));
  EXPECT_EQ(heard.size(), 1u);
  EXPECT_EQ(service.revision(), rev + 1);
  std::remove(path.c_str());
}

TEST(MapServiceRefresh, LoadAndClearLeaveNothingPendingAndKeepTheSetting) {
  MapService service(RobotParams(), everyFive(50));
  const std::string path = ::testing::TempDir() + "octotrav_service_load.ot";
  ASSERT_TRUE(service.insertScan(floorPatch(-0.5, 1.0)));
  ASSERT_TRUE(service.save(path));
  ASSERT_TRUE(service.insertScan(floorPatch(0.0, 2.0)));
  ASSERT_EQ(service.pendingScans(), 1u);
  ASSERT_TRUE(service.load(path));
  EXPECT_EQ(service.pendingScans(), 0u);
  EXPECT_FALSE(service.untilIdleRefresh().has_value());
  // The loaded copies update every five scans too, both of them.
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(service.insertScan(floorPatch(0.0, 3.0 + i)));
    EXPECT_EQ(service.pendingScans(), static_cast<unsigned>(i + 1));
  }
  ASSERT_TRUE(service.clear());
  EXPECT_EQ(service.pendingScans(), 0u);
  EXPECT_FALSE(service.untilIdleRefresh().has_value());
  ASSERT_TRUE(service.clear());  // both copies cleared
  EXPECT_EQ(service.pendingScans(), 0u);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace octotrav::server
