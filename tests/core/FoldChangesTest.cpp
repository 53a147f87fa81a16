#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "MapTestUtils.h"
#include "octree_trav/ChangedVoxels.h"
#include "octree_trav/EstimateLog.h"
#include "octree_trav/FootprintStateCache.h"

namespace octotrav {
namespace {

using test::Box;
using test::castScan;
using test::testParams;

// Every leaf of b holds what the same leaf of a holds: score, variance and flags, bit for bit.
void expectSameScores(const TraversabilityMap& a, const TraversabilityMap& b) {
  std::size_t scored = 0;
  for (auto it = a.tree().begin_leafs(), end = a.tree().end_leafs(); it != end; ++it) {
    const TravOcTreeNode* n = b.tree().search(it.getKey(), it.getDepth());
    ASSERT_NE(n, nullptr);
    ASSERT_EQ(it->scoreQuantized(), n->scoreQuantized());
    ASSERT_EQ(it->sigma2Quantized(), n->sigma2Quantized());
    ASSERT_EQ(it->flags(), n->flags());
    scored += it->scoreQuantized() != TravOcTreeNode::kNoScore;
  }
  EXPECT_EQ(a.tree().getNumLeafNodes(), b.tree().getNumLeafNodes());
  EXPECT_GT(scored, 100u);
}

// A scene with what every rule of the footprint reads: steps whose risers are faces, a low
// beam (an obstacle under the clearance), a ramp, and a box that moves (voxels freed again).
std::vector<Box> stepsBeamRampAndAMovingBox() {
  std::vector<Box> boxes = {{1.0, 1.6, -0.5, 0.5, 0, 0.3}};
  for (int s = 0; s < 4; ++s) {  // a stair flight: 0.12 m risers, 0.25 m treads
    boxes.push_back({-2.0 + 0.25 * s, -1.0, 1.0, 2.5, 0, 0.12 * (s + 1)});
  }
  boxes.push_back({-1.0, 1.0, -3.0, -2.6, 0.25, 0.35});  // a beam at 0.25 m
  for (int s = 0; s < 8; ++s) {                          // a ramp of thin slabs rising 0.03 m each
    boxes.push_back({2.0 + 0.1 * s, 3.0, 2.0, 3.0, 0, 0.03 * (s + 1)});
  }
  return boxes;
}

// A deck 0.9 m over the floor with a step on it, and a box moving on the floor beneath (the
// first box): seen from above and from below the deck in turn, columns change on both storeys.
std::vector<Box> deckWithAStepOverAMovingBox() {
  return {{-1.0, -0.6, -0.5, 0.5, 0, 0.3},
          {-2.5, 2.5, -2.5, 2.5, 0.9, 1.0},
          {0.5, 2.5, -2.5, 2.5, 1.0, 1.15}};
}

// Twin maps on the same scans, one folding the changes into the footprints it kept and one
// estimating every dependent voxel anew, hold the same bits after every scan; the folding one
// did fold (the comparison is not between two maps that both estimated anew). The sensor is
// at the given heights in turn.
void runTwins(unsigned refresh_every, double res,
              std::vector<Box> boxes = stepsBeamRampAndAMovingBox(),
              std::vector<float> heights = {0.6f}, std::size_t capacity = 0) {
  RobotParams p = testParams(res);
  p.max_range_m = 10.0;
  TraversabilityMap fold(p), anew(p);
  anew.setFoldChanges(false);
  ASSERT_TRUE(fold.foldChanges());
  ASSERT_FALSE(anew.foldChanges());
  for (TraversabilityMap* m : {&fold, &anew}) m->setRefreshEvery(refresh_every);
  if (capacity > 0) fold.setFoldCapacity(capacity);
  std::size_t retained = 0, kept_before = 0;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  std::size_t folded = 0, folded_grown = 0;
  for (int scan = 0; scan < 24; ++scan) {
    if (scan % 6 == 3) {
      boxes[0].x0 += 0.4;
      boxes[0].x1 += 0.4;
    }
    const octomap::point3d o(static_cast<float>(u(rng)), static_cast<float>(u(rng)),
                             heights[static_cast<std::size_t>(scan) % heights.size()]);
    std::mt19937 rng_scan(static_cast<unsigned>(scan));
    const octomap::Pointcloud pc = castScan(o, boxes, rng_scan, p.max_range_m);
    for (TraversabilityMap* m : {&fold, &anew}) ASSERT_TRUE(m->insertScanWorld(pc, o).isOk());
    if (scan == 15) {
      // Touches change flags and counts around them: folded in as any change is.
      std::vector<TouchObservation> touches;
      for (double x = -0.5; x <= 0.5; x += 0.05) touches.push_back({x, 0.3, 0.01, 1.0});
      touches.push_back({4.0, 4.0, 0.0, 1.0});  // where no ground was seen: filled in
      for (TraversabilityMap* m : {&fold, &anew}) ASSERT_TRUE(m->applyTouches(touches).isOk());
    }
    if (fold.traversabilityPending()) continue;
    folded += fold.foldStats().folded;
    folded_grown += fold.foldStats().folded_grown;
    retained += fold.foldStats().kept < kept_before;
    kept_before = fold.foldStats().kept;
    if (capacity > 0) {
      EXPECT_LE(fold.foldStats().kept, capacity);
    }
    EXPECT_EQ(anew.foldStats().folded, 0u);
    expectSameScores(fold, anew);
  }
  for (TraversabilityMap* m : {&fold, &anew}) m->refreshTraversability();
  expectSameScores(fold, anew);
  EXPECT_GT(folded, 1000u);
  EXPECT_GT(folded_grown, 1000u);  // supports that grew were folded into too
  if (capacity > 0) {
    EXPECT_GE(retained, 3u) << "the table never filled";
  }
  EXPECT_GT(fold.foldStats().kept, 0u);
  EXPECT_EQ(anew.foldStats().kept, 0u);
}

TEST(FoldChanges, TwinMapsHoldTheSameBitsScanAfterScan) { runTwins(1, 0.05); }

TEST(FoldChanges, TheSameWithTheUpdateEveryThreeScans) { runTwins(3, 0.05); }

TEST(FoldChanges, TheSameAtTenCentimetres) { runTwins(1, 0.1); }

// A table too small for the map fills again and again: each time only the footprints the
// update folds into stay.
TEST(FoldChanges, TheSameWhenTheTableFills) {
  runTwins(1, 0.05, stepsBeamRampAndAMovingBox(), {0.6f}, 16000);
}

// An update that folds in scans from above and below a deck: the changed columns hold changes
// on both storeys, and each voxel reads the faces of its own.
TEST(FoldChanges, TheSameOnTwoStoreys) {
  runTwins(3, 0.05, deckWithAStepOverAMovingBox(), {0.6f, 1.6f});
}

// The server's two copies take turns: the one that computes records its estimates and the
// footprints it kept, the other replays both. Each copy, in its turn to compute, folds into
// what the other kept, and the two stay equal to a map that folds every scan itself.
void runCopiesTakingTurns(std::size_t capacity) {
  RobotParams p = testParams(0.05);
  p.max_range_m = 10.0;
  TraversabilityMap a(p), b(p), alone(p);
  if (capacity > 0) {
    for (TraversabilityMap* m : {&a, &b, &alone}) m->setFoldCapacity(capacity);
  }
  std::vector<Box> boxes = stepsBeamRampAndAMovingBox();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  EstimateLog log;
  std::size_t folded[2] = {0, 0};
  std::size_t retained = 0, kept_before = 0;
  for (int scan = 0; scan < 12; ++scan) {
    if (scan == 6) {
      boxes[0].x0 += 0.4;
      boxes[0].x1 += 0.4;
    }
    const octomap::point3d o(static_cast<float>(u(rng)), static_cast<float>(u(rng)), 0.6f);
    std::mt19937 rng_scan(static_cast<unsigned>(scan));
    const octomap::Pointcloud pc = castScan(o, boxes, rng_scan, p.max_range_m);
    TraversabilityMap& first = scan % 2 == 0 ? a : b;
    TraversabilityMap& second = scan % 2 == 0 ? b : a;
    log.clear();
    first.recordEstimatesTo(&log);
    ASSERT_TRUE(first.insertScanWorld(pc, o).isOk());
    first.recordEstimatesTo(nullptr);
    folded[scan % 2] += first.foldStats().folded;
    second.replayEstimatesFrom(&log);
    ASSERT_TRUE(second.insertScanWorld(pc, o).isOk());
    second.replayEstimatesFrom(nullptr);
    EXPECT_EQ(log.mismatches(), 0u);
    ASSERT_TRUE(alone.insertScanWorld(pc, o).isOk());
    EXPECT_EQ(a.foldStats().kept, alone.foldStats().kept);
    EXPECT_EQ(b.foldStats().kept, alone.foldStats().kept);
    retained += alone.foldStats().kept < kept_before;
    kept_before = alone.foldStats().kept;
    expectSameScores(alone, a);
    expectSameScores(alone, b);
  }
  // Both copies folded in their turns (after the first scan, which had nothing kept).
  EXPECT_GT(folded[0], 1000u);
  EXPECT_GT(folded[1], 1000u);
  if (capacity > 0) {
    EXPECT_GE(retained, 1u) << "the table never filled";
  }
}

TEST(FoldChanges, CopiesTakingTurnsKeepWhatTheOtherFolded) { runCopiesTakingTurns(0); }

// The table fills: the copy that computes keeps only what it folds into, and so does the other.
TEST(FoldChanges, CopiesTakingTurnsWhenTheTableFills) { runCopiesTakingTurns(12000); }

// Voxels finer than the footprint's face columns allow (a 0.35 m footprint at 0.03 m is 24
// columns across): nothing is kept or looked up, and the map is what estimating anew gives.
TEST(FoldChanges, VoxelsTooFineForTheStateKeepNothing) {
  RobotParams p = testParams(0.03);
  p.max_range_m = 6.0;
  TraversabilityMap fold(p), anew(p);
  anew.setFoldChanges(false);
  for (int scan = 0; scan < 3; ++scan) {
    const octomap::point3d o(0.3f * scan, 0, 0.6f);
    std::mt19937 rng_scan(static_cast<unsigned>(scan));
    const octomap::Pointcloud pc = castScan(o, stepsBeamRampAndAMovingBox(), rng_scan, 6.0);
    for (TraversabilityMap* m : {&fold, &anew}) ASSERT_TRUE(m->insertScanWorld(pc, o).isOk());
    EXPECT_EQ(fold.foldStats().kept, 0u);
    EXPECT_EQ(fold.foldStats().folded, 0u);
  }
  expectSameScores(fold, anew);
}

TEST(FoldChanges, TurningItOffForgetsWhatWasKept) {
  RobotParams p = testParams(0.1);
  p.max_range_m = 10.0;
  TraversabilityMap map(p);
  std::mt19937 rng(3);
  const octomap::point3d o(0, 0, 0.6f);
  ASSERT_TRUE(map.insertScanWorld(castScan(o, stepsBeamRampAndAMovingBox(), rng, 10.0), o).isOk());
  EXPECT_GT(map.foldStats().kept, 0u);
  map.setFoldChanges(false);
  EXPECT_EQ(map.foldStats().kept, 0u);
  map.setFoldChanges(true);
  ASSERT_TRUE(map.insertScanWorld(castScan(o, stepsBeamRampAndAMovingBox(), rng, 10.0), o).isOk());
  EXPECT_EQ(map.foldStats().folded, 0u);  // nothing kept yet to fold into
  EXPECT_GT(map.foldStats().kept, 0u);
  map.recomputeAll();  // the index is rebuilt: what was kept described the old one
  EXPECT_EQ(map.foldStats().kept, 0u);
}

TEST(FootprintStateCache, FindsWhatWasInsertedThroughGrowthUntilForgotten) {
  FootprintStateCache cache(100000);
  std::vector<uint64_t> keys;
  std::mt19937_64 rng(5);
  std::set<uint64_t> seen;
  while (keys.size() < 20000) {
    const uint64_t k = FootprintStateCache::packKey(
        static_cast<uint16_t>(rng()), static_cast<uint16_t>(rng()), static_cast<uint16_t>(rng()));
    if (seen.insert(k).second) keys.push_back(k);
  }
  std::vector<uint32_t> slots;
  for (uint64_t k : keys) {
    ASSERT_EQ(cache.find(k), FootprintStateCache::kNone);
    slots.push_back(cache.insert(k));
    cache.at(slots.back()).plane.count = static_cast<int32_t>(k & 0x7FFFFFFF);
  }
  EXPECT_EQ(cache.size(), keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    ASSERT_EQ(cache.find(keys[i]), slots[i]);
    EXPECT_EQ(cache.at(slots[i]).plane.count, static_cast<int32_t>(keys[i] & 0x7FFFFFFF));
    EXPECT_FALSE(cache.at(slots[i]).valid);
  }
  EXPECT_EQ(cache.find(FootprintStateCache::packKey(1, 2, 3) + (uint64_t{1} << 48)),
            FootprintStateCache::kNone);
  EXPECT_TRUE(cache.fits(80000));
  EXPECT_FALSE(cache.fits(80001));
  EXPECT_GT(cache.memoryBytes(), keys.size() * sizeof(FootprintState));
  // Keeping only some, it finds those with what they held and nothing else; it takes new
  // keys again.
  std::vector<uint64_t> some(keys.begin(), keys.begin() + 100);
  some.push_back(keys[5]);                                    // given twice
  some.push_back(FootprintStateCache::packKey(7, 7, 7) + 1);  // never inserted
  cache.retainOnly(some);
  EXPECT_EQ(cache.size(), 100u);
  for (std::size_t i = 0; i < 100; ++i) {
    const uint32_t slot = cache.find(keys[i]);
    ASSERT_NE(slot, FootprintStateCache::kNone);
    EXPECT_EQ(cache.at(slot).plane.count, static_cast<int32_t>(keys[i] & 0x7FFFFFFF));
  }
  EXPECT_EQ(cache.find(keys[100]), FootprintStateCache::kNone);
  EXPECT_EQ(cache.find(some.back()), FootprintStateCache::kNone);
  const uint32_t fresh = cache.insert(keys[100]);
  EXPECT_EQ(cache.find(keys[100]), fresh);
  EXPECT_EQ(cache.size(), 101u);
  cache.clear();
  EXPECT_EQ(cache.size(), 0u);
  EXPECT_EQ(cache.find(keys[0]), FootprintStateCache::kNone);
}

TEST(ChangedVoxels, FindsEveryChangeNearAColumn) {
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> xy(32700, 32840), z(32760, 32780);
  std::vector<VoxelChange> changes;
  std::set<uint64_t> keys;
  while (changes.size() < 500) {
    VoxelChange c;
    c.after.kx = static_cast<uint16_t>(xy(rng));
    c.after.ky = static_cast<uint16_t>(xy(rng));
    c.after.kz = static_cast<uint16_t>(z(rng));
    c.has_after = changes.size() % 3 != 0;
    c.had_before = !c.has_after || changes.size() % 2 == 0;
    c.before = c.after;
    if (!keys.insert(FootprintStateCache::packKey(c.after.kx, c.after.ky, c.after.kz)).second) {
      continue;
    }
    changes.push_back(c);
  }
  ChangedVoxels cv;
  cv.assign(changes);
  EXPECT_EQ(cv.size(), changes.size());
  for (int probe = 0; probe < 200; ++probe) {
    const int kx = xy(rng), ky = xy(rng), r = probe % 12;
    std::multiset<uint64_t> want, got, around;
    for (const VoxelChange& c : changes) {
      const IndexedVoxel& v = c.either();
      if (std::abs(v.kx - kx) <= r && std::abs(v.ky - ky) <= r) {
        want.insert(FootprintStateCache::packKey(v.kx, v.ky, v.kz));
      }
    }
    cv.forEachNear(kx, ky, r, [&](const VoxelChange& c) {
      const IndexedVoxel& v = c.either();
      // Only the cells (8 x 8 columns) that meet the square are visited.
      EXPECT_LE(std::abs((v.kx >> 3) - (kx >> 3)), (r >> 3) + 1);
      const uint64_t k = FootprintStateCache::packKey(v.kx, v.ky, v.kz);
      if (std::abs(v.kx - kx) <= r && std::abs(v.ky - ky) <= r) got.insert(k);
      around.insert(k);
    });
    EXPECT_EQ(got, want);
    for (uint64_t k : around) EXPECT_EQ(around.count(k), 1u);  // each change once
  }
  cv.clear();
  std::size_t n = 0;
  cv.forEachNear(32768, 32768, 100, [&](const VoxelChange&) { ++n; });
  EXPECT_EQ(n, 0u);
}

}  // namespace
}  // namespace octotrav
