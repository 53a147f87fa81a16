#include <gtest/gtest.h>

#include <array>
#include <random>
#include <set>
#include <sstream>

#include "FullRecompute.h"
#include "MapTestUtils.h"

namespace octotrav {
namespace {

using test::addEndpoints;
using test::Box;
using test::castScan;
using test::expectEqualToFullRecompute;
using test::sampleSurface;
using test::testParams;

class IncrementalUpdateModes : public ::testing::TestWithParam<InsertionMode> {};

TEST_P(IncrementalUpdateModes, LongRandomSequenceEqualsFullRecomputation) {
  RobotParams p = testParams(0.1);
  p.max_range_m = 12.0;
  TraversabilityMap map(p);
  map.setInsertionMode(GetParam());
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  std::vector<Box> boxes = {{1, 1.6, -0.5, 0.5, 0, 0.3},
                            {-2, -1.5, 1, 3, 0, 1.5},
                            {-1, 1, -3, -2.6, 0.25, 0.35},
                            {2.5, 3.5, 2, 3, 0, 0.12}};
  for (int scan = 0; scan < 40; ++scan) {
    // The scene changes now and then, so voxels are also removed again (moving obstacles).
    if (scan % 10 == 5) {
      boxes[0].x0 += 0.7;
      boxes[0].x1 += 0.7;
    }
    const octomap::point3d o(static_cast<float>(u(rng)), static_cast<float>(u(rng)), 0.6f);
    auto r = map.insertScanWorld(castScan(o, boxes, rng, p.max_range_m), o);
    ASSERT_TRUE(r.isOk()) << r.status().message();
    if (scan % 13 == 12) expectEqualToFullRecompute(map);
  }
  expectEqualToFullRecompute(map);
}

INSTANTIATE_TEST_SUITE_P(IncrementalUpdate, IncrementalUpdateModes,
                         ::testing::Values(InsertionMode::kFast, InsertionMode::kExact),
                         [](const ::testing::TestParamInfo<InsertionMode>& i) {
                           return std::string(i.param == InsertionMode::kFast ? "Fast" : "Exact");
                         });

// The update run once every few scans (or only when asked) folds all pending scans in at once;
// the result is the same full recomputation's.
TEST(IncrementalUpdate, RefreshEveryFewScansEqualsFullRecomputation) {
  for (unsigned every : {3u, 0u}) {
    RobotParams p = testParams(0.1);
    p.max_range_m = 12.0;
    TraversabilityMap map(p);
    map.setRefreshEvery(every);
    EXPECT_EQ(map.refreshEvery(), every);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-4.0, 4.0);
    std::vector<Box> boxes = {{1, 1.6, -0.5, 0.5, 0, 0.3}, {-2, -1.5, 1, 3, 0, 1.5}};
    std::size_t updates = 0;
    for (int scan = 0; scan < 14; ++scan) {
      if (scan == 7) boxes[0].x0 += 0.7, boxes[0].x1 += 0.7;
      const octomap::point3d o(static_cast<float>(u(rng)), static_cast<float>(u(rng)), 0.6f);
      auto r = map.insertScanWorld(castScan(o, boxes, rng, p.max_range_m), o);
      ASSERT_TRUE(r.isOk()) << r.status().message();
      EXPECT_EQ(r->traversability_updated, every != 0 && scan % every == every - 1);
      if (r->traversability_updated) {
        ++updates;
        EXPECT_EQ(map.pendingScans(), 0u);
        EXPECT_FALSE(map.traversabilityPending());
        expectEqualToFullRecompute(map);
      } else {
        EXPECT_EQ(r->voxels_recomputed, 0u);
        EXPECT_GT(map.pendingScans(), 0u);
      }
    }
    EXPECT_EQ(updates, every == 0 ? 0u : 14u / every);
    ASSERT_TRUE(map.traversabilityPending());
    // A save now would keep stale scores for good: refused, and nothing is lost.
    const std::string path = ::testing::TempDir() + "octotrav_pending.ot";
    const Status refused = map.save(path);
    EXPECT_EQ(refused.code(), StatusCode::kFailedPrecondition);
    EXPECT_NE(refused.message().find("refreshTraversability"), std::string::npos);
    EXPECT_GT(map.refreshTraversability(), 0u);
    expectEqualToFullRecompute(map);
    EXPECT_TRUE(map.save(path).isOk());
    std::remove(path.c_str());
  }
}

TEST(IncrementalUpdate, PendingScansLeaveNewGroundUnscoredUntilTheUpdate) {
  RobotParams p = testParams(0.1);
  p.max_range_m = 12.0;
  TraversabilityMap map(p);
  map.setRefreshEvery(0);
  std::mt19937 rng(3);
  const octomap::point3d o(0.f, 0.f, 0.6f);
  ASSERT_TRUE(map.insertScanWorld(castScan(o, {}, rng, p.max_range_m), o).isOk());
  // The ground is in the tree and the index at once; its scores wait for the update.
  const MapCounts pending = map.counts();
  EXPECT_GT(pending.surface_voxels, 100u);
  EXPECT_EQ(pending.traversable, 0u);
  EXPECT_EQ(map.pendingScans(), 1u);
  EXPECT_GT(map.refreshTraversability(), 100u);
  const MapCounts done = map.counts();
  EXPECT_EQ(done.surface_voxels, pending.surface_voxels);
  EXPECT_GT(done.traversable, 100u);
  EXPECT_EQ(map.pendingScans(), 0u);
  EXPECT_EQ(map.refreshTraversability(), 0u);  // nothing left
}

// The server publishes lastChangedVoxels() after a refresh of its own: it must list what the
// refresh changed, and the refresh must count as a change.
TEST(IncrementalUpdate, ARefreshOnItsOwnIsAChangeWithItsOwnVoxels) {
  RobotParams p = testParams(0.1);
  p.max_range_m = 12.0;
  TraversabilityMap map(p);
  map.setRefreshEvery(0);
  std::mt19937 rng(5);
  const octomap::point3d o(0.f, 0.f, 0.6f);
  ASSERT_TRUE(map.insertScanWorld(castScan(o, {}, rng, p.max_range_m), o).isOk());
  // Nothing was scored yet, so the scan changed no score.
  EXPECT_TRUE(map.lastChangedVoxels().empty());
  const uint64_t rev = map.revision();
  const std::size_t recomputed = map.refreshTraversability();
  EXPECT_EQ(map.revision(), rev + 1);
  std::size_t scored = 0;
  map.index().forEach([&](const IndexedVoxel& v) {
    if (v.surface() && v.t_q != TravOcTreeNode::kNoScore) ++scored;
  });
  EXPECT_GT(scored, 100u);
  EXPECT_LE(scored, recomputed);
  // Every voxel that got a score is listed once, and only those.
  std::set<std::array<uint16_t, 3>> listed;
  for (const auto& k : map.lastChangedVoxels()) {
    EXPECT_TRUE(listed.insert({k[0], k[1], k[2]}).second);
    const IndexedVoxel* v = map.index().find(k);
    ASSERT_NE(v, nullptr);
    EXPECT_NE(v->t_q, TravOcTreeNode::kNoScore);
  }
  EXPECT_EQ(listed.size(), scored);
  // Nothing pending: no change, and the last change's voxels stay as they were.
  EXPECT_EQ(map.refreshTraversability(), 0u);
  EXPECT_EQ(map.revision(), rev + 1);
  EXPECT_EQ(map.lastChangedVoxels().size(), scored);
}

TEST(IncrementalUpdate, RemeasuringWithoutChangeRecomputesNothing) {
  RobotParams p = testParams(0.1);
  TraversabilityMap map(p);
  const auto floor = sampleSurface(-2, 2, -2, 2, 0.05, [](double, double) { return 0.012; });
  addEndpoints(map, floor);
  addEndpoints(map, floor);  // n reaches saturation (2)
  // The same heights again: counts grow past saturation, the means stay: nothing to recompute.
  EXPECT_EQ(addEndpoints(map, floor), 0u);
  // One voxel measured 8 cm higher moves its mean by 2 cm: it and its neighbourhood are
  // recomputed.
  const octomap::point3d up(0.02f, 0.02f, 0.09f);
  EXPECT_GT(addEndpoints(map, {up, up, up, up}), 10u);
}

TEST(IncrementalUpdate, RecomputedCountDependsOnTheChangeNotOnTheMapSize) {
  RobotParams p = testParams(0.1);
  std::size_t counts[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    const double half = i == 0 ? 10.0 : 20.0;  // 20 m and 40 m squares
    TraversabilityMap map(p);
    addEndpoints(
        map, sampleSurface(-half, half, -half, half, 0.05, [](double, double) { return 0.012; }));
    const std::size_t surface = map.counts().surface_voxels;
    EXPECT_GT(surface, 4 * half * half * 99);
    // A 30 x 30 cm patch of rubble on the floor.
    counts[i] = addEndpoints(map, test::boxSurface(0.0, 0.3, 0.0, 0.3, 0.1, 0.2, 0.1));
    // Around a 0.3 m patch, within the read radius and one index cell: a few thousand voxels.
    EXPECT_LT(counts[i], 8000u) << "of " << surface;
    EXPECT_GT(counts[i], 16u);
  }
  EXPECT_EQ(counts[0], counts[1]);
}

// A loaded map knows how far each stored estimate read where its node says so (a support that
// stayed at the footprint, a voxel that is not a surface): the next scan recomputes what it
// would have recomputed in the map that was saved (only the voxels whose support grew are
// recomputed by any change nearby), and the two maps stay the same voxel for voxel.
TEST(IncrementalUpdate, ALoadedMapRecomputesWhatTheSavedMapWould) {
  RobotParams p = testParams(0.1);
  p.max_range_m = 12.0;
  TraversabilityMap saved(p);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  const std::vector<Box> boxes = {{1, 1.6, -0.5, 0.5, 0, 0.3}, {-2, -1.5, 1, 3, 0, 1.5}};
  for (int scan = 0; scan < 6; ++scan) {
    const octomap::point3d o(static_cast<float>(u(rng)), static_cast<float>(u(rng)), 0.6f);
    ASSERT_TRUE(saved.insertScanWorld(castScan(o, boxes, rng, p.max_range_m), o).isOk());
  }
  std::stringstream s(std::ios::in | std::ios::out | std::ios::binary);
  ASSERT_TRUE(saved.tree().write(s));
  auto back = TravOcTree::readStream(s, "saved");
  ASSERT_TRUE(back.isOk()) << back.status().message();
  TraversabilityMap loaded(p, std::move(back.value()));
  for (int scan = 0; scan < 3; ++scan) {
    const octomap::point3d o(static_cast<float>(u(rng)), static_cast<float>(u(rng)), 0.6f);
    const octomap::Pointcloud pc = castScan(o, boxes, rng, p.max_range_m);
    auto a = saved.insertScanWorld(pc, o);
    auto b = loaded.insertScanWorld(pc, o);
    ASSERT_TRUE(a.isOk() && b.isOk());
    EXPECT_GT(a->recomputed_footprint, 100u);
    EXPECT_EQ(b->recomputed_footprint, a->recomputed_footprint) << "scan " << scan;
    EXPECT_EQ(b->voxels_recomputed - b->recomputed_grown,
              a->voxels_recomputed - a->recomputed_grown)
        << "scan " << scan;
    EXPECT_GE(b->recomputed_grown, a->recomputed_grown);
  }
  std::size_t compared = 0;
  for (auto it = saved.tree().begin_leafs(), end = saved.tree().end_leafs(); it != end; ++it) {
    const TravOcTreeNode* n = loaded.tree().search(it.getKey(), it.getDepth());
    ASSERT_NE(n, nullptr);
    ASSERT_EQ(it->scoreQuantized(), n->scoreQuantized());
    ASSERT_EQ(it->sigma2Quantized(), n->sigma2Quantized());
    ASSERT_EQ(it->flags(), n->flags());
    ++compared;
  }
  EXPECT_GT(compared, 1000u);
  expectEqualToFullRecompute(loaded);
}

// The update counts its surface estimates by the support they took: on a dense floor the
// footprint, on LiDAR rings a metre apart a support grown to span them.
TEST(IncrementalUpdate, CountsTheRecomputedVoxelsByTheSupportTheyTook) {
  {
    TraversabilityMap map(testParams(0.1));
    addEndpoints(map, sampleSurface(-2, 2, -2, 2, 0.05, [](double, double) { return 0.012; }));
    const octomap::point3d up(0.02f, 0.02f, 0.09f);
    const std::size_t n = addEndpoints(map, {up, up, up, up});
    EXPECT_GT(map.lastRecomputedFootprint(), 10u);
    EXPECT_EQ(map.lastRecomputedGrown(), 0u);
    EXPECT_LE(map.lastRecomputedFootprint() + map.lastRecomputedGrown(), n);
  }
  {
    TraversabilityMap map(testParams(0.1));
    std::vector<octomap::point3d> rings;
    for (const double r : {3.0, 4.0, 5.0}) {
      for (double a = 0.0; a < 2.0 * M_PI; a += 0.005) {
        rings.emplace_back(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)),
                           0.012f);
      }
    }
    addEndpoints(map, rings);
    EXPECT_GT(map.lastRecomputedGrown(), 100u);
    // A return between two rings: the ring voxels around it grew their support over it.
    const octomap::point3d between(4.5f, 0.0f, 0.012f);
    const std::size_t n = addEndpoints(map, {between, between});
    EXPECT_GT(map.lastRecomputedGrown(), 10u);
    EXPECT_LE(map.lastRecomputedFootprint() + map.lastRecomputedGrown(), n);
  }
}

// A hit that leaves a free voxel free (the ray of a far point through a doorway, the edge of
// the ground) changes nothing an estimate reads: estimates read occupied voxels only. It is
// counted as unchanged and recomputes nothing; the same hit in unknown space makes the voxel
// occupied, and the floor around it is recomputed.
TEST(IncrementalUpdate, AHitThatLeavesAFreeVoxelFreeRecomputesNothing) {
  for (const bool made_free : {true, false}) {
    TraversabilityMap map(testParams(0.05));
    addEndpoints(map,
                 sampleSurface(-1.0, 1.0, -1.0, 1.0, 0.025, [](double, double) { return 0.012; }));
    const octomap::point3d above(0.2f, 0.1f, 0.32f);  // in the floor voxels' clearance
    TravOcTree& tree = map.mutableTree();
    octomap::OcTreeKey k;
    ASSERT_TRUE(tree.coordToKeyChecked(above, k));
    if (made_free) {
      for (int i = 0; i < 20; ++i) tree.updateNode(k, false);
      ASSERT_FALSE(tree.isNodeOccupied(tree.search(k)));
    }
    octomap::Pointcloud pc;
    pc.push_back(above);
    const octomap::point3d origin(0.2f, 0.1f, 1.0f);
    auto r = map.insertScanWorld(pc, origin);
    ASSERT_TRUE(r.isOk()) << r.status().message();
    const TravOcTreeNode* node = tree.search(k);
    ASSERT_NE(node, nullptr);
    EXPECT_EQ(tree.isNodeOccupied(node), !made_free);
    if (made_free) {
      EXPECT_EQ(r->voxels_changed, r->voxels_unchanged);
      EXPECT_EQ(r->voxels_recomputed, 0u);
    } else {
      EXPECT_GT(r->voxels_changed, r->voxels_unchanged);
      EXPECT_GT(r->voxels_recomputed, 100u);
    }
    expectEqualToFullRecompute(map);
  }
}

}  // namespace
}  // namespace octotrav
