// A slab seen from both sides (a deck over a floor, scanned from the floor and from the deck):
// its top is ground, its underside never is (docs/traversability.md, "Surface voxels").
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <tuple>
#include <vector>

#include "FullRecompute.h"
#include "MapTestUtils.h"

namespace octotrav::test {
namespace {

struct Slab {
  double x0, x1, y0, y1, bottom, top;
};

// The range along (dx, dy, dz) from o to the floor z = 0 or the slab, whichever is nearer;
// max_range when neither is hit.
double castRay(const octomap::point3d& o, double dx, double dy, double dz, const Slab& s,
               double max_range) {
  double best = max_range;
  if (dz < -1e-9) best = std::min(best, -o.z() / dz);
  double t0 = 0, t1 = best;
  const double org[3] = {o.x(), o.y(), o.z()}, dir[3] = {dx, dy, dz};
  const double lo[3] = {s.x0, s.y0, s.bottom}, hi[3] = {s.x1, s.y1, s.top};
  for (int i = 0; i < 3; ++i) {
    if (std::abs(dir[i]) < 1e-12) {
      if (org[i] < lo[i] || org[i] > hi[i]) return best;
      continue;
    }
    double ta = (lo[i] - org[i]) / dir[i], tb = (hi[i] - org[i]) / dir[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return best;
  }
  return t0 > 0 ? std::min(best, t0) : best;
}

// A spinning LiDAR with 61 rings from -60 to +60 degrees, 1 degree apart in azimuth.
octomap::Pointcloud scanFrom(const octomap::point3d& o, const Slab& s, std::mt19937& rng) {
  constexpr double kMaxRange = 20.0;
  std::normal_distribution<double> noise(0.0, 0.01);
  octomap::Pointcloud pc;
  for (int ring = -30; ring <= 30; ++ring) {
    const double el = 2.0 * ring * kDeg;
    for (int az = 0; az < 360; ++az) {
      const double a = az * kDeg;
      const double dx = std::cos(el) * std::cos(a), dy = std::cos(el) * std::sin(a);
      const double dz = std::sin(el);
      const double r = castRay(o, dx, dy, dz, s, kMaxRange);
      if (r >= kMaxRange) continue;
      const double rn = r + noise(rng);
      pc.push_back(static_cast<float>(o.x() + rn * dx), static_cast<float>(o.y() + rn * dy),
                   static_cast<float>(o.z() + rn * dz));
    }
  }
  return pc;
}

class SlabSeenFromBothSides : public ::testing::TestWithParam<std::tuple<double, double>> {};

TEST_P(SlabSeenFromBothSides, TopIsGroundUndersideIsNot) {
  const double res = std::get<0>(GetParam());
  const double thickness = std::get<1>(GetParam());
  const Slab deck{2.0, 8.0, -3.0, 3.0, 3.0 - thickness, 3.0};
  // The deck's top scanned from the deck alone, and the same with the floor's scans (beside
  // the deck and under it) first: seen from below too, the top must answer as before.
  TraversabilityMap top_only(testParams(res)), both(testParams(res));
  const std::vector<octomap::point3d> floor_sensors = {
      {0.0f, 0.0f, 0.6f}, {5.0f, 0.0f, 0.6f}, {5.0f, -4.5f, 0.6f}, {3.0f, 2.0f, 0.6f}};
  const std::vector<octomap::point3d> deck_sensors = {{5.0f, 0.0f, 3.6f},
                                                      {3.5f, 1.5f, 3.6f},
                                                      {6.5f, -1.5f, 3.6f},
                                                      {3.5f, -1.5f, 3.6f},
                                                      {6.5f, 1.5f, 3.6f}};
  std::mt19937 rng(7);
  for (const auto& o : floor_sensors) {
    ASSERT_TRUE(both.insertScanWorld(scanFrom(o, deck, rng), o).isOk());
  }
  for (const auto& o : deck_sensors) {
    const octomap::Pointcloud scan = scanFrom(o, deck, rng);
    ASSERT_TRUE(top_only.insertScanWorld(scan, o).isOk());
    ASSERT_TRUE(both.insertScanWorld(scan, o).isOk());
  }
  top_only.refreshTraversability();
  both.refreshTraversability();

  // Places on the deck's top, at least a footprint and a voxel from its edges.
  int asked = 0, traversable = 0;
  for (double x = 2.6; x <= 7.4; x += 0.4) {
    for (double y = -2.4; y <= 2.4; y += 0.4) {
      ++asked;
      const VoxelAnswer alone = top_only.query(x, y, 3.0);
      const VoxelAnswer seen = both.query(x, y, 3.0);
      if (alone.state != TravState::kTraversable) continue;
      ++traversable;
      ASSERT_TRUE(seen.found) << x << " " << y;
      EXPECT_NEAR(seen.z, 3.0, res) << x << " " << y;
      EXPECT_EQ(seen.state, TravState::kTraversable) << x << " " << y << " t " << seen.t;
      // Asked at the underside's height, the top answers (within the clearance) or nothing:
      // the underside never does.
      const VoxelAnswer under = both.query(x, y, deck.bottom);
      if (under.found) {
        EXPECT_GT(under.z, 3.0 - res) << x << " " << y;
      }
    }
  }
  EXPECT_GE(traversable, asked * 3 / 4)
      << "the deck's own scans: " << traversable << " of " << asked << " places traversable";

  // Where the slab is thicker than its top voxels and the noise, its underside's voxels are in
  // the map, occupied, and none is a surface voxel.
  if (thickness >= 3 * res) {
    int underside = 0;
    both.index().forEach([&](const IndexedVoxel& v) {
      const auto c = both.voxelCentre(v.key());
      if (std::abs(v.z - deck.bottom) < 0.5 * res && c[0] > deck.x0 + res && c[0] < deck.x1 - res &&
          c[1] > deck.y0 + res && c[1] < deck.y1 - res) {
        ++underside;
        EXPECT_FALSE(v.surface()) << c[0] << " " << c[1] << " " << v.z;
        EXPECT_TRUE(v.flags & kFlagSeenFromBelow) << c[0] << " " << c[1] << " " << v.z;
      }
    });
    EXPECT_GT(underside, 100);
  }

  // The floor beside and under the deck is ground as any floor.
  for (const auto& xy : {std::pair{1.0, -1.0}, std::pair{4.0, 1.0}, std::pair{6.0, -1.0}}) {
    const VoxelAnswer floor = both.query(xy.first, xy.second, 0.0);
    ASSERT_TRUE(floor.found);
    EXPECT_NEAR(floor.z, 0.0, res);
    EXPECT_EQ(floor.state, TravState::kTraversable) << xy.first << " " << xy.second;
  }
}

// Scans of both levels in turn, the update after each (folding what it kept): every voxel as a
// full recomputation gives it, as the undersides' voxels come, are seen from above through
// noise, and go.
TEST(SlabSeenFromBothSides, IncrementalUpdateEqualsFullRecomputation) {
  for (double res : {0.05, 0.1}) {
    const Slab deck{2.0, 5.0, -1.5, 1.5, 2.95, 3.0};
    TraversabilityMap map(testParams(res));
    std::mt19937 rng(11);
    const std::vector<octomap::point3d> sensors = {{3.5f, 0.0f, 0.6f},  {3.5f, 0.0f, 3.6f},
                                                   {1.0f, 1.0f, 0.6f},  {2.8f, 0.8f, 3.6f},
                                                   {4.0f, -1.0f, 0.6f}, {4.2f, -0.6f, 3.6f}};
    for (const auto& o : sensors) {
      ASSERT_TRUE(map.insertScanWorld(scanFrom(o, deck, rng), o).isOk());
      expectEqualToFullRecompute(map);
    }
  }
}

// A platform's edge seen from its top: rays over the edge pass at its level; then a scan from
// the floor sends rays along the edge, below the step limit, and nothing else near it. The
// drop is observed by that free space alone: the edge's places become non-traversable with a
// low variance, and the incremental update equals a full recomputation.
TEST(SlabSeenFromBothSides, ADropSeenLaterByFreeSpaceAlone) {
  const double res = 0.05;
  const Slab platform{-2.0, 2.0, -2.0, 2.0, 0.0, 1.0};
  TraversabilityMap map(testParams(res));
  std::mt19937 rng(3);
  // From 2 m and more off the edge: rays over it fall below the step limit only beyond the
  // footprints of its places.
  for (const octomap::point3d& top :
       {octomap::point3d(0.0f, 0.3f, 1.6f), octomap::point3d(-0.5f, -0.3f, 1.6f),
        octomap::point3d(-1.0f, 0.0f, 1.6f)}) {
    ASSERT_TRUE(map.insertScanWorld(scanFrom(top, platform, rng), top).isOk());
  }
  // The edge's places that are not yet a hazard (the drop not seen), within 0.2 m of the edge.
  std::vector<octomap::OcTreeKey> edge;
  map.index().forEach([&](const IndexedVoxel& v) {
    const auto c = map.voxelCentre(v.key());
    if (!v.surface() || c[0] < 1.8 || std::abs(c[1]) > 1.0 || std::abs(v.z - 1.0) > 0.05) return;
    const VoxelAnswer a = map.query(c[0], c[1], c[2]);
    if (a.found && a.key == v.key() && a.state != TravState::kNonTraversable) {
      edge.push_back(v.key());
    }
  });
  ASSERT_GE(edge.size(), 10u);
  // Level rays 0.12 m beyond the edge, 0.2-0.25 m below the top, that end far away.
  octomap::Pointcloud along;
  const octomap::point3d o(2.12f, -6.0f, 0.78f);
  for (int i = -20; i <= 20; ++i) {
    for (double z : {0.77, 0.75}) {
      along.push_back(static_cast<float>(2.12 + 0.002 * i), 14.0f, static_cast<float>(z));
    }
  }
  ASSERT_TRUE(map.insertScanWorld(along, o).isOk());
  std::size_t now_hazard = 0;
  for (const auto& k : edge) {
    const auto c = map.voxelCentre(k);
    const VoxelAnswer a = map.query(c[0], c[1], c[2]);
    if (std::abs(c[1]) < 0.8 && a.state == TravState::kNonTraversable) ++now_hazard;
  }
  EXPECT_GE(now_hazard, edge.size() / 2) << "of " << edge.size();
  EXPECT_EQ(map.query(0.0, 0.0, 1.0).state, TravState::kTraversable);
  expectEqualToFullRecompute(map);
}

INSTANTIATE_TEST_SUITE_P(ThicknessAndResolution, SlabSeenFromBothSides,
                         ::testing::Combine(::testing::Values(0.05, 0.1),
                                            ::testing::Values(0.05, 0.1, 0.3, 0.5)));

}  // namespace
}  // namespace octotrav::test
