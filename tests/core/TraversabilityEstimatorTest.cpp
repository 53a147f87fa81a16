#include "octree_trav/TraversabilityEstimator.h"

#include <gtest/gtest.h>

#include "MapTestUtils.h"
#include "octree_trav/SparseKernel.h"

namespace octotrav {
namespace {

using test::addEndpoints;
using test::boxSurface;
using test::kDeg;
using test::sampleSurface;
using test::testParams;

constexpr double kZ0 = 0.012;  // floors sit inside a voxel layer, not on a boundary

VoxelEstimate explainAt(const TraversabilityMap& map, double x, double y, double z) {
  const VoxelAnswer a = map.query(x, y, z);
  EXPECT_TRUE(a.found) << "no surface voxel at " << x << " " << y << " " << z;
  return map.explain(a.key);
}

TEST(SparseKernel, IsOneAtZeroAndZeroFromItsLengthOn) {
  EXPECT_DOUBLE_EQ(sparseKernel(0.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(sparseKernel(1.0, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(sparseKernel(2.0, 1.0), 0.0);
  double prev = 1.0;
  for (double d = 0.05; d < 1.0; d += 0.05) {
    const double k = sparseKernel(d, 1.0);
    EXPECT_LT(k, prev);
    EXPECT_GT(k, 0.0);
    prev = k;
  }
}

TEST(TraversabilityEstimator, FlatFloorIsTraversableWithLowCost) {
  TraversabilityMap map(testParams());
  addEndpoints(map, sampleSurface(-2, 2, -2, 2, 0.025, [](double, double) { return kZ0; }));
  const VoxelAnswer a = map.query(0.0, 0.0, 0.0);
  ASSERT_TRUE(a.found);
  EXPECT_EQ(a.state, TravState::kTraversable);
  EXPECT_LT(a.t, 0.05f);
  EXPECT_LT(a.sigma2, map.params().sigma2_threshold);
  const VoxelEstimate e = map.explain(a.key);
  EXPECT_NEAR(e.slope_rad, 0.0, 1 * kDeg);
  EXPECT_NEAR(e.step_m, 0.0, 0.005);
  EXPECT_FALSE(e.blocked);
}

class TiltedPlane : public ::testing::TestWithParam<double> {};

TEST_P(TiltedPlane, SlopeIsTheTiltWithinOneDegree) {
  const double deg = GetParam();
  TraversabilityMap map(testParams());
  const double g = std::tan(deg * kDeg);
  addEndpoints(map, sampleSurface(-1.5, 1.5, -1.5, 1.5, 0.02, [&](double x, double y) {
                 return kZ0 + g * (0.8 * x + 0.6 * y);
               }));
  const VoxelEstimate e = explainAt(map, 0.0, 0.0, kZ0);
  EXPECT_NEAR(e.slope_rad / kDeg, deg, 1.0);
  const double s_crit = map.params().slope_critical_rad;
  if (deg * kDeg >= s_crit) {
    EXPECT_FLOAT_EQ(e.t, 1.f);
  } else {
    EXPECT_LT(e.t, 1.f);
    EXPECT_NEAR(
        e.t,
        map.params().weight_slope * e.slope_rad / s_crit +
            map.params().weight_step * e.step_m / map.params().step_critical_m +
            map.params().weight_roughness * e.roughness_m / map.params().roughness_critical_m,
        1e-3);
  }
}

INSTANTIATE_TEST_SUITE_P(Angles, TiltedPlane, ::testing::Values(0.0, 5.0, 10.0, 20.0, 25.0, 35.0));

TEST(TraversabilityEstimator, StepHeightIsTheJumpLessTheSlopeAllowance) {
  TraversabilityMap map(testParams());
  const double H = 0.12;
  addEndpoints(map, sampleSurface(-2, 2, -2, 2, 0.025,
                                  [&](double x, double) { return x < 0 ? kZ0 : kZ0 + H; }));
  // Next to the edge and 0.2 m from it, the flat ground allows nothing: the step is the jump,
  // and the slope is the level ground's, not a plane's leaning across the edge.
  for (double x : {-0.025, -0.225}) {
    const VoxelEstimate e = explainAt(map, x, 0.0, kZ0);
    EXPECT_NEAR(e.step_m, H, 0.01) << x;
    EXPECT_LT(e.slope_rad, 1 * kDeg) << x;
  }
  // Far from the edge the step is out of the footprint.
  EXPECT_NEAR(explainAt(map, -1.0, 0.0, kZ0).step_m, 0.0, 0.005);
  // On a 20 degree ramp a neighbour at distance d lies d tan(20 deg) higher: no step.
  TraversabilityMap ramp(testParams());
  const double g = std::tan(20 * kDeg);
  addEndpoints(ramp,
               sampleSurface(-2, 2, -2, 2, 0.02, [&](double x, double) { return kZ0 + g * x; }));
  EXPECT_LT(explainAt(ramp, 0.0, 0.0, kZ0).step_m, 0.01);
}

TEST(TraversabilityEstimator, RoughnessIsTheRmsResidualOfThePlane) {
  TraversabilityMap map(testParams(0.05));
  const double a = 0.008;
  std::vector<octomap::point3d> pts;
  for (int i = -40; i <= 40; ++i)
    for (int j = -40; j <= 40; ++j)
      pts.emplace_back(0.05f * i + 0.025f, 0.05f * j + 0.025f,
                       static_cast<float>(kZ0 + 0.012 + (((i + j) & 1) ? a : -a)));
  addEndpoints(map, pts);
  const VoxelEstimate e = explainAt(map, 0.025, 0.025, kZ0);
  EXPECT_NEAR(e.roughness_m, a, 0.0015);
  EXPECT_NEAR(e.slope_rad, 0.0, 1 * kDeg);
}

TEST(TraversabilityEstimator, VarianceIsThePriorAloneAndFallsAsSupportGrows) {
  const RobotParams p = testParams();
  TraversabilityMap map(p);
  addEndpoints(map, {octomap::point3d(0.025f, 0.025f, kZ0)});
  VoxelAnswer a = map.query(0.025, 0.025, kZ0);
  ASSERT_TRUE(a.found);
  // The voxel keeps sigma2 to a relative 2^-12 (TravOcTreeNode::quantiseSigma2).
  EXPECT_NEAR(a.sigma2, p.prior_variance, p.prior_variance / 4096);
  EXPECT_EQ(a.state, TravState::kUnknown);
  float prev = a.sigma2;
  // Grow a patch ring by ring around the voxel: sigma2 never rises and ends below threshold.
  for (int r = 1; r <= 24; ++r) {
    std::vector<octomap::point3d> ring;
    for (int i = -r; i <= r; ++i)
      for (int j = -r; j <= r; ++j)
        if (std::max(std::abs(i), std::abs(j)) == r)
          ring.emplace_back(0.025f + 0.05f * i, 0.025f + 0.05f * j, kZ0);
    addEndpoints(map, ring);
    a = map.query(0.025, 0.025, kZ0);
    EXPECT_LE(a.sigma2, prev) << "ring " << r;
    prev = a.sigma2;
  }
  EXPECT_LT(prev, p.sigma2_threshold);
  EXPECT_EQ(a.state, TravState::kTraversable);
  // More endpoints in the same voxels (up to saturation) lower it further or keep it.
  addEndpoints(map, sampleSurface(-1, 1, -1, 1, 0.05, [](double, double) { return kZ0; }));
  EXPECT_LE(map.query(0.025, 0.025, kZ0).sigma2, prev);
}

TEST(TraversabilityEstimator, FloorUnderALowTableIsBlockedByClearance) {
  TraversabilityMap map(testParams());
  addEndpoints(map, sampleSurface(-2, 2, -2, 2, 0.025, [](double, double) { return kZ0; }));
  addEndpoints(map, boxSurface(-0.5, 0.5, -0.5, 0.5, 0.26, 0.29, 0.025));  // table top at 0.25 m
  const VoxelAnswer under = map.query(0.0, 0.0, 0.0);
  ASSERT_TRUE(under.found);
  EXPECT_NEAR(under.z, 0.025, 1e-6);  // the floor, not the table, answers at floor height
  EXPECT_TRUE(map.explain(under.key).blocked);
  EXPECT_EQ(under.state, TravState::kNonTraversable);
  EXPECT_FLOAT_EQ(under.t, 1.f);
  // Far from the table the floor is fine.
  EXPECT_EQ(map.query(-1.5, -1.5, 0.0).state, TravState::kTraversable);
}

TEST(TraversabilityEstimator, BeamAboveTheClearanceDoesNotMatter) {
  TraversabilityMap map(testParams());
  addEndpoints(map, sampleSurface(-2, 2, -2, 2, 0.025, [](double, double) { return kZ0; }));
  addEndpoints(map, boxSurface(-2, 2, -0.1, 0.1, 0.62, 0.7, 0.025));  // beam 0.6 m up
  const VoxelAnswer a = map.query(0.0, 0.0, 0.0);
  EXPECT_FALSE(map.explain(a.key).blocked);
  EXPECT_EQ(a.state, TravState::kTraversable);
}

TEST(TraversabilityEstimator, WallBesideAVoxelBlocksIt) {
  TraversabilityMap map(testParams());
  addEndpoints(map, sampleSurface(-2, 2, -2, 2, 0.025, [](double, double) { return kZ0; }));
  addEndpoints(map, boxSurface(0.2, 0.3, -2, 2, 0.05, 1.0, 0.025));
  const VoxelAnswer near_wall = map.query(0.0, 0.0, 0.0);
  EXPECT_TRUE(map.explain(near_wall.key).blocked);
  EXPECT_EQ(near_wall.state, TravState::kNonTraversable);
  EXPECT_EQ(map.query(-1.0, 0.0, 0.0).state, TravState::kTraversable);
}

TEST(TraversabilityEstimator, DropEdgeIsNotTraversable) {
  TraversabilityMap map(testParams());
  addEndpoints(map, sampleSurface(-3, 0, -2, 2, 0.025, [](double, double) { return kZ0; }));
  addEndpoints(map, sampleSurface(0.05, 3, -2, 2, 0.025, [](double, double) { return kZ0 - 2.0; }));
  const VoxelAnswer edge = map.query(-0.025, 0.0, 0.0);
  ASSERT_TRUE(edge.found);
  EXPECT_NE(edge.state, TravState::kTraversable);
  EXPECT_GT(map.explain(edge.key).missing_sectors, 1);
  EXPECT_EQ(map.query(-2.0, 0.0, 0.0).state, TravState::kTraversable);
}

TEST(TraversabilityEstimator, DeckThreeMetresOverAFloorIsNeverAStep) {
  TraversabilityMap map(testParams());
  addEndpoints(map, sampleSurface(-2, 2, -2, 2, 0.025, [](double, double) { return kZ0; }));
  addEndpoints(map, sampleSurface(0.0, 2, -2, 2, 0.025, [](double, double) { return kZ0 + 3.0; }));
  const VoxelAnswer floor = map.query(0.5, 0.0, 0.0);
  const VoxelAnswer deck = map.query(0.5, 0.0, 3.0);
  ASSERT_TRUE(floor.found);
  ASSERT_TRUE(deck.found);
  EXPECT_NEAR(floor.z, 0.025, 1e-6);
  EXPECT_NEAR(deck.z, 3.025, 1e-6);
  EXPECT_EQ(floor.state, TravState::kTraversable);
  EXPECT_EQ(deck.state, TravState::kTraversable);
  EXPECT_NEAR(map.explain(floor.key).step_m, 0.0, 0.005);
  EXPECT_EQ(map.column(0.5, 0.0).size(), 2u);
}

// A stair flight seen from below: the risers (vertical faces) are seen, the treads are not. The
// nosings lie on one plane of the flight's mean slope, so only the faces show the steps.
std::vector<octomap::point3d> risersOnly(double rise, double run, int steps) {
  std::vector<octomap::point3d> pts;
  for (int i = 0; i < steps; ++i)
    for (double z = i * rise + 0.005; z <= (i + 1) * rise + 1e-9; z += 0.01)
      for (double y = -1.5; y <= 1.5 + 1e-9; y += 0.02)
        pts.emplace_back(static_cast<float>(1.012 + i * run), static_cast<float>(y),
                         static_cast<float>(z));
  return pts;
}

TEST(TraversabilityEstimator, StairRisersSeenFromBelowAreSteps) {
  TraversabilityMap map(testParams());
  const double rise = 0.15, run = 0.30;
  addEndpoints(map, risersOnly(rise, run, 8));
  // The nosing of riser 3: riser 4 rises from its level 0.3 m ahead, inside the footprint.
  const VoxelAnswer nosing = map.query(1.012 + 3 * run, 0.0, 4 * rise);
  ASSERT_TRUE(nosing.found);
  const VoxelEstimate e = map.explain(nosing.key);
  // The face's height less the rise the fitted slope gives across one column.
  const double expected = rise - map.resolution() * std::tan(e.slope_rad);
  EXPECT_NEAR(e.step_m, expected, 0.02);
  EXPECT_GE(nosing.t, map.params().t_threshold);
  EXPECT_NE(nosing.state, TravState::kTraversable);
}

TEST(TraversabilityEstimator, SlabSeenFromAboveAndBelowIsNoStep) {
  TraversabilityMap map(testParams());
  // A 0.2 m deck, 3 m up, whose top, underside and side faces were all seen: every deck
  // column is a stack of voxels from the underside to the top, which is the slab, not a face
  // rising from the deck.
  addEndpoints(map, boxSurface(-2.0, 2.0, -2.0, 2.0, 2.8 + kZ0, 3.0 + kZ0, 0.02));
  for (double y : {0.0, 1.6, 1.8}) {  // the middle, and near the side face
    const VoxelAnswer deck = map.query(0.0, y, 3.0);
    ASSERT_TRUE(deck.found);
    const VoxelEstimate e = map.explain(deck.key);
    EXPECT_NEAR(e.step_m, 0.0, 0.005) << "y " << y;
    // At 1.8 m the footprint reaches past the deck's edge, where nothing was seen: unknown.
    EXPECT_EQ(deck.state, y < 1.7 ? TravState::kTraversable : TravState::kUnknown) << "y " << y;
  }
}

TEST(TraversabilityEstimator, LowerGroundInTheFootprintIsAnObservedDrop) {
  // A platform whose top stands 0.4 m over the floor around it (deeper than the neighbour
  // band, within the clearance): near its edges the footprint holds the floor below, a drop
  // the robot would fall down, known with a low variance; its middle is traversable.
  for (double res : {0.05, 0.1}) {
    TraversabilityMap map(testParams(res));
    std::vector<octomap::point3d> pts =
        sampleSurface(-2, 4, -2, 2, res / 2, [](double x, double y) {
          return (x >= 0.0 && x <= 2.0 && std::abs(y) <= 1.0) ? 0.4 + kZ0 : kZ0;
        });
    addEndpoints(map, pts);
    for (double x : {0.1, 1.9}) {
      const VoxelAnswer edge = map.query(x, 0.0, 0.4);
      ASSERT_TRUE(edge.found) << res << " " << x;
      EXPECT_EQ(edge.state, TravState::kNonTraversable) << res << " " << x;
      EXPECT_LT(edge.sigma2, map.params().sigma2_threshold) << res << " " << x;
      EXPECT_GE(map.explain(edge.key).step_m, map.params().step_critical_m);
    }
    const VoxelAnswer middle = map.query(1.0, 0.0, 0.4);
    ASSERT_TRUE(middle.found);
    EXPECT_EQ(middle.state, TravState::kTraversable) << res;
  }
}

TEST(TraversabilityEstimator, AKerbIsAStepOfLevelGroundNotASlope) {
  // A 0.15 m kerb (under the 0.2 m step limit): a plane fitted across it leans some 25 degrees.
  // Both sides are level ground: near the kerb, on either side, the slope is the level's, the
  // step is the kerb, and the robot may climb it.
  for (double res : {0.05, 0.1}) {
    TraversabilityMap map(testParams(res));
    const double H = 0.15;
    addEndpoints(map, sampleSurface(-2, 2, -2, 2, res / 2,
                                    [&](double x, double) { return x < 0 ? kZ0 : kZ0 + H; }));
    for (double x : {-0.2, -0.5 * res, 0.5 * res, 0.2}) {
      const double z = x < 0 ? kZ0 : kZ0 + H;
      const VoxelAnswer a = map.query(x, 0.3, z);
      ASSERT_TRUE(a.found) << res << " " << x;
      const VoxelEstimate e = map.explain(a.key);
      EXPECT_LT(e.slope_rad, 3 * kDeg) << res << " " << x;
      EXPECT_NEAR(e.step_m, H, 0.03) << res << " " << x;
      EXPECT_EQ(a.state, TravState::kTraversable) << res << " " << x << " t " << a.t;
    }
  }
}

TEST(TraversabilityEstimator, GroundSeenThroughWhatLiesAtTheVoxelsLevelIsNoFooting) {
  // A tilted (10 degree) top 0.3 m over the floor, with the floor seen beneath it, between its
  // voxels, in columns 0.15 m and more from v: no slope puts ground under ground, so what v
  // stands on is seen through (leaves, a mesh), not solid, whatever the slope's allowance.
  TraversabilityMap map(testParams());
  const double g = std::tan(10 * kDeg);
  std::vector<octomap::point3d> pts =
      sampleSurface(-1, 1, -1, 1, 0.025, [&](double x, double) { return 0.3 + kZ0 + g * x; });
  std::vector<octomap::point3d> ground;
  for (double y = -1.0; y <= 1.0; y += 0.2) {
    for (double x = -1.0; x <= 1.0; x += 0.2) {
      if (std::hypot(x, y) < 0.15) continue;
      ground.emplace_back(static_cast<float>(x), static_cast<float>(y),
                          static_cast<float>(0.3 + kZ0 + g * x - 0.22));
    }
  }
  TraversabilityMap solid(testParams());
  addEndpoints(solid, pts);
  pts.insert(pts.end(), ground.begin(), ground.end());
  addEndpoints(map, pts);
  const VoxelAnswer top = solid.query(0.0, 0.0, 0.3);
  ASSERT_TRUE(top.found);
  EXPECT_EQ(top.state, TravState::kTraversable);
  const VoxelAnswer seen = map.query(0.0, 0.0, 0.3);
  ASSERT_TRUE(seen.found);
  EXPECT_NEAR(seen.z, top.z, 1e-9);
  EXPECT_EQ(seen.state, TravState::kNonTraversable);
  EXPECT_TRUE(map.explain(seen.key).blocked);
  // Below the step limit (0.12 m under the top: grass blades over the ground) it is footing.
  TraversabilityMap grass(testParams());
  std::vector<octomap::point3d> low =
      sampleSurface(-1, 1, -1, 1, 0.025, [&](double x, double) { return 0.3 + kZ0 + g * x; });
  for (const auto& p : ground) low.emplace_back(p.x(), p.y(), p.z() + 0.1f);
  addEndpoints(grass, low);
  EXPECT_FALSE(grass.explain(grass.query(0.0, 0.0, 0.3).key).blocked);
}

TEST(TraversabilityEstimator, RampVoxelsStackedAcrossALayerAreNoStep) {
  TraversabilityMap map(testParams());
  // A 25 deg ramp: where its surface crosses a voxel boundary inside a column, two voxels of
  // that column are occupied; that is the slope, not a face.
  const double g = std::tan(25 * kDeg);
  addEndpoints(map,
               sampleSurface(-1.5, 1.5, -1.5, 1.5, 0.01, [&](double x, double) { return g * x; }));
  for (double x = -0.5; x <= 0.5 + 1e-9; x += 0.05) {
    const VoxelEstimate e = explainAt(map, x, 0.0, g * x);
    EXPECT_LT(e.step_m, 0.01) << "x " << x;
  }
}

// LiDAR rings: dense along a ring, far apart across rings. The support grows to span rings.
std::vector<octomap::point3d> rings(const std::vector<double>& radii) {
  std::vector<octomap::point3d> pts;
  for (double r : radii)
    for (double a = -0.5; a <= 0.5; a += 0.02 / r)
      pts.emplace_back(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)),
                       static_cast<float>(kZ0));
  return pts;
}

TEST(TraversabilityEstimator, OpenGroundBetweenLidarRingsIsTraversable) {
  TraversabilityMap map(testParams());
  addEndpoints(map, rings({10.0, 10.7, 11.4, 12.1, 12.8, 13.5}));
  const VoxelAnswer on_ring = map.query(11.39, 0.0, 0.0);
  ASSERT_TRUE(on_ring.found);
  const VoxelEstimate e = map.explain(on_ring.key);
  EXPECT_GT(e.support_radius_m, map.params().footprint_radius_m);
  EXPECT_EQ(on_ring.state, TravState::kTraversable);
  // Between two rings there is no voxel: the rings around it agree, the prediction answers.
  const VoxelAnswer between = map.query(11.75, 0.0, 0.0);
  ASSERT_TRUE(between.found);
  EXPECT_TRUE(between.flags & kFlagInferred);
  EXPECT_EQ(between.state, TravState::kTraversable);
  EXPECT_NEAR(between.z, 0.025, 1e-6);
  // Inside the innermost ring (the blind spot) and past the outermost no ring crosses: unknown.
  EXPECT_EQ(map.query(5.0, 0.0, 0.0).state, TravState::kUnknown);
  EXPECT_FALSE(map.query(5.0, 0.0, 0.0).found);
  EXPECT_EQ(map.query(17.5, 0.0, 0.0).state, TravState::kUnknown);
}

TEST(TraversabilityEstimator, GapBetweenRingsThatDisagreeIsNotTraversable) {
  TraversabilityMap map(testParams());
  // Rings on flat ground, then a wall standing on the outer ring: the ground between the rings
  // next to the wall is blocked by it, and the rings do not agree.
  addEndpoints(map, rings({10.0, 10.7, 11.4}));
  addEndpoints(map, boxSurface(11.4, 11.5, -1.0, 1.0, 0.05, 1.0, 0.025));
  EXPECT_NE(map.query(11.2, 0.0, 0.0).state, TravState::kTraversable);
}

TEST(TraversabilityEstimator, LoneRingWithNothingAroundStaysUnknown) {
  TraversabilityMap map(testParams());
  addEndpoints(map, rings({10.0, 20.0}));
  EXPECT_EQ(map.query(19.99, 0.0, 0.0).state, TravState::kUnknown);
  EXPECT_EQ(map.query(15.0, 0.0, 0.0).state, TravState::kUnknown);  // the gap no ring crosses
}

}  // namespace
}  // namespace octotrav
