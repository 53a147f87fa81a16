// The service's second copy of the map takes the estimates the first computed for the same
// change (EstimateLog) instead of computing them again, and both copies answer as a map that
// computed everything itself.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "octree_trav/RobotParams.h"
#include "octree_trav/TraversabilityMap.h"
#include "server/service/MapService.h"

namespace octotrav::server {
namespace {

/// A floor patch x in [x0, x0 + 1.5], y in [-1, 1] with a 0.12 m step at x = 0.5, seen from
/// 1 m above (x0, 0) (sensor frame = map frame shifted).
ScanIn floorPatch(double x0, double stamp_s) {
  ScanIn scan;
  scan.stamp_s = stamp_s;
  scan.sensor_pose.x = x0;
  scan.sensor_pose.z = 1.0;
  for (double x = x0; x <= x0 + 1.5 + 1e-9; x += 0.025) {
    for (double y = -1.0; y <= 1.0 + 1e-9; y += 0.025) {
      const double z = x > 0.5 ? 0.12 : 0.0;
      scan.xyz.insert(scan.xyz.end(), {static_cast<float>(x - x0), static_cast<float>(y),
                                       static_cast<float>(z - 1.0)});
    }
  }
  return scan;
}

octomap::Pointcloud cloudOf(const ScanIn& s) {
  octomap::Pointcloud pc;
  for (std::size_t i = 0; i + 2 < s.xyz.size(); i += 3)
    pc.push_back(s.xyz[i], s.xyz[i + 1], s.xyz[i + 2]);
  return pc;
}

TEST(MapServiceEstimateShare, TheSecondCopyTakesTheFirstsEstimatesAndBothAnswerAsAlone) {
  MapService service(RobotParams{}, MapServiceConfig{});
  TraversabilityMap alone(RobotParams{});
  std::vector<std::array<double, 3>> probes;
  for (double x = -0.8; x <= 2.0; x += 0.2) probes.push_back({x, 0.1, x > 0.5 ? 0.12 : 0.0});
  std::size_t scored = 0;
  for (int i = 0; i < 6; ++i) {
    const ScanIn scan = floorPatch(-1.0 + 0.4 * i, i);
    ASSERT_TRUE(service.insertScan(scan));
    const octomap::pose6d T(octomap::point3d(static_cast<float>(scan.sensor_pose.x), 0.f, 1.f),
                            octomath::Quaternion(1.f, 0.f, 0.f, 0.f));
    ASSERT_TRUE(alone.insertScan(cloudOf(scan), T));
    // Each scan makes the other copy the one read: both are compared in turn.
    auto got = service.queryPoints(probes);
    ASSERT_TRUE(got);
    for (std::size_t k = 0; k < probes.size(); ++k) {
      const VoxelAnswer want = alone.query(probes[k][0], probes[k][1], probes[k][2]);
      const VoxelAnswer& a = got->voxels[k];
      ASSERT_EQ(a.found, want.found) << "scan " << i << " probe " << k;
      scored += a.found && std::isfinite(a.t);
      EXPECT_EQ(a.key, want.key);
      EXPECT_TRUE((std::isnan(a.t) && std::isnan(want.t)) || a.t == want.t);
      EXPECT_TRUE((std::isnan(a.sigma2) && std::isnan(want.sigma2)) || a.sigma2 == want.sigma2);
    }
  }
  EXPECT_GT(scored, 20u);
  EXPECT_EQ(service.estimatesReplayed(), 6u);  // one update per scan, each taken
  EXPECT_EQ(service.estimateMismatches(), 0u);
}

}  // namespace
}  // namespace octotrav::server
