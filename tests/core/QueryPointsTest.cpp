#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "MapTestUtils.h"
#include "octree_trav/TraversabilityMap.h"

namespace octotrav {
namespace {

template <typename T>
bool sameBits(T a, T b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Rings of endpoints on a floor, a deck over part of it and a box standing on it: measured
// columns, columns between rings (predicted), and places where nothing answers.
TraversabilityMap ringMap(double res) {
  TraversabilityMap map(test::testParams(res));
  std::vector<octomap::point3d> pts = test::ringsAndDeck(res);
  for (const auto& p : test::boxSurface(-2.0, -1.5, -0.5, 0.0, 0.012, 0.4, res / 2))
    pts.push_back(p);
  test::addEndpoints(map, pts);
  return map;
}

void expectBatchEqualsSingle(double res, unsigned seed) {
  TraversabilityMap map = ringMap(res);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> xy(-5.5, 5.5);
  std::vector<std::array<double, 3>> pts;
  for (int i = 0; i < 3000; ++i) {
    const double z = i % 4 == 0 ? 1.2 : (i % 7 == 0 ? xy(rng) * 0.2 : 0.0);
    pts.push_back({xy(rng), xy(rng), z});
  }
  // Pairs of points in one column at one height (one prediction for both where predicted).
  for (int i = 0; i < 300; ++i) {
    const double cx = (std::floor(pts[i][0] / res) + 0.5) * res;
    const double cy = (std::floor(pts[i][1] / res) + 0.5) * res;
    pts.push_back({cx - 0.2 * res, cy + 0.2 * res, pts[i][2]});
    pts.push_back({cx + 0.2 * res, cy - 0.2 * res, pts[i][2]});
  }
  // Repeated points, and points the map cannot hold.
  pts.push_back(pts[5]);
  pts.push_back(pts[5]);
  pts.push_back({std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0});
  pts.push_back({1e9, 0.0, 0.0});
  // A large batch (cached predictions, two threads) and a small one (neither).
  for (unsigned threads : {1u, 2u, 0u}) {
    map.setQueryThreads(std::max(1u, threads));
    if (threads == 0) pts.resize(40);
    // Made anew, then asked again (from the kept predictions); each against single queries
    // made anew.
    map.setPredictionMemo(true);
    const std::vector<VoxelAnswer> made = map.queryPoints(pts);
    const std::vector<VoxelAnswer> batch = map.queryPoints(pts);
    map.setPredictionMemo(false);
    ASSERT_EQ(made.size(), pts.size());
    ASSERT_EQ(batch.size(), pts.size());
    int found = 0, inferred = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const VoxelAnswer one = map.query(pts[i][0], pts[i][1], pts[i][2]);
      ASSERT_EQ(one.found, made[i].found) << "point " << i;
      EXPECT_TRUE(sameBits(one.t, made[i].t)) << "point " << i;
      EXPECT_EQ(one.key, made[i].key) << "point " << i;
      const VoxelAnswer& b = batch[i];
      ASSERT_EQ(one.found, b.found) << "point " << i;
      EXPECT_EQ(one.key, b.key) << "point " << i;
      EXPECT_TRUE(sameBits(one.x, b.x)) << "point " << i;
      EXPECT_TRUE(sameBits(one.y, b.y)) << "point " << i;
      EXPECT_TRUE(sameBits(one.z, b.z)) << "point " << i;
      EXPECT_TRUE(sameBits(one.t, b.t)) << "point " << i;
      EXPECT_TRUE(sameBits(one.sigma2, b.sigma2)) << "point " << i;
      EXPECT_EQ(one.state, b.state) << "point " << i;
      EXPECT_EQ(one.flags, b.flags) << "point " << i;
      EXPECT_EQ(one.touch_count, b.touch_count) << "point " << i;
      found += one.found;
      inferred += (one.flags & kFlagInferred) != 0;
    }
    // The points must exercise each way of answering.
    if (threads == 0) {
      EXPECT_GT(inferred, 2);
      continue;
    }
    EXPECT_GT(found - inferred, 100);
    EXPECT_GT(inferred, 100);
    EXPECT_GT(static_cast<int>(pts.size()) - found, 100);
  }
}

TEST(QueryPoints, BatchEqualsSingleQueriesAt5cm) { expectBatchEqualsSingle(0.05, 1); }
TEST(QueryPoints, BatchEqualsSingleQueriesAt10cm) { expectBatchEqualsSingle(0.1, 2); }

TEST(QueryPoints, EmptyBatchAndEmptyMap) {
  TraversabilityMap map(test::testParams());
  EXPECT_TRUE(map.queryPoints({}).empty());
  const auto out = map.queryPoints({{0.0, 0.0, 0.0}, {1.0, 2.0, 3.0}});
  ASSERT_EQ(out.size(), 2u);
  EXPECT_FALSE(out[0].found);
  EXPECT_EQ(out[1].z, 3.0);
}

}  // namespace
}  // namespace octotrav
