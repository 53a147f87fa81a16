// The service keeps predictions in both copies of its map (--prediction-memo on, the default) and
// answers as a service that keeps none, scan after scan; off, it keeps none.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "octree_trav/RobotParams.h"
#include "server/service/MapService.h"

namespace octotrav::server {
namespace {

/// LiDAR-like rings on a floor (z 0.012) around (cx, 0), seen from 1 m above it: the columns
/// between the rings are predicted.
ScanIn rings(double cx, double stamp_s) {
  ScanIn scan;
  scan.stamp_s = stamp_s;
  scan.sensor_pose.x = cx;
  scan.sensor_pose.z = 1.0;
  for (double r = 0.8; r < 4.0; r += 0.6) {
    for (double a = 0; a < 2 * M_PI; a += 0.004) {
      scan.xyz.insert(scan.xyz.end(), {static_cast<float>(r * std::cos(a)),
                                       static_cast<float>(r * std::sin(a)), -0.988f});
    }
  }
  return scan;
}

std::vector<std::array<double, 3>> probes() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(-4.0, 5.0), y(-4.0, 4.0);
  std::vector<std::array<double, 3>> pts(2000);
  for (auto& p : pts) p = {x(rng), y(rng), 0.0};
  return pts;
}

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(MapServicePredictionMemo, BothCopiesKeepPredictionsAndAnswerAsWithout) {
  MapServiceConfig on_config, off_config;
  off_config.prediction_memo = false;
  MapService on(RobotParams{}, on_config), off(RobotParams{}, off_config);
  const auto pts = probes();
  int predicted = 0;
  for (int i = 0; i < 4; ++i) {
    // Each scan makes the other copy the one that answers.
    const ScanIn scan = rings(0.3 * i, i);
    ASSERT_TRUE(on.insertScan(scan));
    ASSERT_TRUE(off.insertScan(scan));
    for (int ask = 0; ask < 2; ++ask) {
      auto a = on.queryPoints(pts);
      auto b = off.queryPoints(pts);
      ASSERT_TRUE(a && b);
      for (std::size_t k = 0; k < pts.size(); ++k) {
        const VoxelAnswer &x = a->voxels[k], &y = b->voxels[k];
        ASSERT_EQ(x.found, y.found) << "scan " << i << " point " << k;
        EXPECT_EQ(x.key, y.key);
        EXPECT_TRUE(sameBits(x.t, y.t)) << "scan " << i << " point " << k;
        EXPECT_TRUE(sameBits(x.sigma2, y.sigma2));
        EXPECT_EQ(x.flags, y.flags);
        predicted += (y.flags & kFlagInferred) != 0;
      }
    }
    // The second ask of each scan found the predictions of the first in the copy that answers.
    EXPECT_GT(on.stats().predictions.hits, 0u) << "scan " << i;
  }
  EXPECT_GT(predicted, 400);
  EXPECT_GT(on.stats().predictions.entries, 0u);
  EXPECT_EQ(off.stats().predictions.entries, 0u);
  EXPECT_EQ(off.stats().predictions.hits, 0u);
}

}  // namespace
}  // namespace octotrav::server
