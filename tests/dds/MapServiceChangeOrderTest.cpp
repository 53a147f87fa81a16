// Changes reach the service's listener in the order of their revisions, whichever threads make
// them: the DDS server publishes MapUpdate from the listener, and a subscriber that applies the
// updates as they come must end with the map's state (a clear published after a later scan would
// wipe that scan from every mirror).
#include <gtest/gtest.h>

#include <algorithm>
#include <mutex>
#include <thread>
#include <vector>

#include "FloorPatchScan.h"
#include "octree_trav/RobotParams.h"
#include "server/service/MapService.h"

namespace octotrav::server {
namespace {

TEST(MapServiceChangeOrder, EveryChangeReachesTheListenerOnceInRevisionOrder) {
  MapServiceConfig config;
  config.refresh_every = 2;
  config.refresh_idle_ms = 1;  // idle refreshes, made by the service itself, race too
  MapService service(RobotParams(), config);
  std::mutex m;
  std::vector<uint64_t> heard;
  std::vector<bool> heard_by_service;
  service.setChangeListener([&](const MapChange& c) {
    std::lock_guard<std::mutex> lock(m);
    heard.push_back(c.revision);
    heard_by_service.push_back(c.by_service);
  });
  std::vector<uint64_t> returned_scans, returned_clears;
  std::thread scans([&] {
    for (int i = 0; i < 40; ++i) {
      auto r = service.insertScan(test::floorPatch(-1.0 + 0.05 * (i % 20), i, 0.6, 0.6, 0.05));
      ASSERT_TRUE(r) << r.status().message();
      returned_scans.push_back(r->revision);
      ASSERT_TRUE(service.refreshIfIdle().isOk());
    }
  });
  std::thread clears([&] {
    for (int i = 0; i < 15; ++i) {
      auto r = service.clear();
      ASSERT_TRUE(r) << r.status().message();
      returned_clears.push_back(r->revision);
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  scans.join();
  clears.join();
  ASSERT_TRUE(service.refreshIfIdle().isOk());
  std::lock_guard<std::mutex> lock(m);
  // Every revision once, in order: 1, 2, ... as the map counted them.
  ASSERT_EQ(heard.size(), service.revision());
  for (std::size_t i = 0; i < heard.size(); ++i) EXPECT_EQ(heard[i], i + 1) << "change " << i;
  // The calls' changes are among them, not marked as the service's own.
  for (const uint64_t r : returned_scans) {
    ASSERT_GE(r, 1u);
    EXPECT_FALSE(heard_by_service[r - 1]) << "scan at revision " << r;
  }
  for (const uint64_t r : returned_clears) EXPECT_FALSE(heard_by_service[r - 1]);
  const std::size_t own =
      static_cast<std::size_t>(std::count(heard_by_service.begin(), heard_by_service.end(), true));
  EXPECT_EQ(heard.size(), returned_scans.size() + returned_clears.size() + own);
}

}  // namespace
}  // namespace octotrav::server
