#include "octree_trav/query/PathCost.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "MapTestUtils.h"
#include "octree_trav/VoxelFlags.h"

namespace octotrav {
namespace {

using test::addEndpoints;
using test::boxSurface;
using test::sampleSurface;
using test::testParams;

// A 4 m x 4 m floor at 0.05 m with a wall 0.5 m high across y in [-0.5, 0.5] at x = 0.5.
// Paths run along y = 0.025 (voxel centres) so that each sample's column is one voxel's.
class PathCostTest : public ::testing::Test {
 protected:
  PathCostTest() : map(testParams()) {
    addEndpoints(map, sampleSurface(-2, 2, -2, 2, 0.025, [](double, double) { return 0.012; }));
    addEndpoints(map, boxSurface(0.45, 0.55, -0.5, 0.5, 0.025, 0.5, 0.025));
  }
  TraversabilityMap map;
};

TEST_F(PathCostTest, FlatGroundCostsItsScoresTimesTheSteps) {
  const std::array<double, 3> a{-0.975, 0.025, 0.0}, b{-0.175, 0.025, 0.0};
  auto r = pathCost(map, {a, b});
  ASSERT_TRUE(r.isOk()) << r.status().message();
  // 0.8 m at 0.05 m: 16 steps and the first vertex.
  EXPECT_EQ(r->samples, 17u);
  EXPECT_DOUBLE_EQ(r->length, 0.8);
  EXPECT_FALSE(r->blocked);
  EXPECT_TRUE(std::isnan(r->first_blocked[0]));
  EXPECT_EQ(r->touched_share, 0.0);
  double cost = 0, max_t = 0;
  for (int k = 1; k <= 16; ++k) {
    const VoxelAnswer v = map.query(-0.975 + 0.05 * k, 0.025, 0.0);
    ASSERT_TRUE(v.found);
    ASSERT_EQ(v.state, TravState::kTraversable);
    cost += v.t * 0.05;
    max_t = std::max<double>(max_t, v.t);
  }
  max_t = std::max<double>(max_t, map.query(a[0], a[1], a[2]).t);
  EXPECT_NEAR(r->cost, cost, 1e-9);
  EXPECT_DOUBLE_EQ(r->max_t, max_t);
  EXPECT_LT(r->cost, 0.8);  // flat ground is far cheaper than an obstacle all along
}

TEST_F(PathCostTest, AWallBlocksThePathAtItsFirstNonTraversableSample) {
  auto r = pathCost(map, {{-0.975, 0.025, 0.0}, {1.475, 0.025, 0.0}});
  ASSERT_TRUE(r.isOk()) << r.status().message();
  ASSERT_TRUE(r->blocked);
  const auto& fb = r->first_blocked;
  // The robot's footprint reaches the wall before its centre does: blocked at or before it.
  EXPECT_LE(fb[0], 0.55);
  EXPECT_GT(fb[0], -0.975);
  EXPECT_DOUBLE_EQ(fb[1], 0.025);
  EXPECT_NE(map.query(fb[0], fb[1], fb[2]).state, TravState::kTraversable);
  // The sample before it is still traversable: it is the first.
  EXPECT_EQ(map.query(fb[0] - 0.05, fb[1], fb[2]).state, TravState::kTraversable);
  auto flat = pathCost(map, {{-0.975, 0.025, 0.0}, {-0.175, 0.025, 0.0}});
  EXPECT_GT(r->cost, flat->cost);
}

TEST_F(PathCostTest, UnknownGroundCostsAsAnObstacle) {
  // Beyond the floor's edge nothing answers: each step costs its length, and no t is known.
  auto r = pathCost(map, {{2.525, 0.025, 0.0}, {3.025, 0.025, 0.0}});
  ASSERT_TRUE(r.isOk());
  EXPECT_EQ(r->samples, 11u);
  EXPECT_NEAR(r->cost, 0.5, 1e-12);
  EXPECT_TRUE(std::isnan(r->max_t));
  EXPECT_TRUE(r->blocked);
  EXPECT_DOUBLE_EQ(r->first_blocked[0], 2.525);
}

TEST_F(PathCostTest, TouchedShareCountsTheSamplesOnTouchedVoxels) {
  ASSERT_TRUE(map.applyTouches({{-0.925, 0.025, 0.03, 1.0}, {-0.875, 0.025, 0.03, 1.0}}).isOk());
  ASSERT_TRUE(map.query(-0.925, 0.025, 0.0).flags & kFlagTouched);
  auto r = pathCost(map, {{-0.975, 0.025, 0.0}, {-0.175, 0.025, 0.0}});
  ASSERT_TRUE(r.isOk());
  EXPECT_DOUBLE_EQ(r->touched_share, 2.0 / 17.0);
}

TEST_F(PathCostTest, BadPolylinesAreRefused) {
  EXPECT_EQ(pathCost(map, {}).status().code(), StatusCode::kInvalidArgument);
  auto nan = pathCost(map, {{0, 0, 0}, {std::nan(""), 0, 0}});
  ASSERT_FALSE(nan.isOk());
  EXPECT_NE(nan.status().message().find("vertex 1"), std::string::npos);
  EXPECT_EQ(pathCost(map, {{0, 0, 0}, {1e9, 0, 0}}).status().code(), StatusCode::kOutOfRange);
  // 120 km at 0.05 m is more samples than one call takes.
  std::vector<std::array<double, 3>> zigzag;
  for (int i = 0; i < 61; ++i) zigzag.push_back({i % 2 ? 1000.0 : -1000.0, 0, 0});
  auto far = pathCost(map, zigzag);
  ASSERT_FALSE(far.isOk());
  EXPECT_NE(far.status().message().find("too long"), std::string::npos);
}

}  // namespace
}  // namespace octotrav
