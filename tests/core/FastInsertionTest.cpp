#include <gtest/gtest.h>
#include <octomap/octomap.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <set>
#include <tuple>
#include <vector>

#include "MapTestUtils.h"
#include "octree_trav/FreeSpaceCaster.h"
#include "octree_trav/MortonKey.h"
#include "octree_trav/MortonSort.h"
#include "octree_trav/PassOverRule.h"
#include "octree_trav/TravOcTree.h"
#include "octree_trav/TraversabilityMap.h"

namespace octotrav {
namespace {

using KeyTuple = std::tuple<int, int, int>;

KeyTuple tupleOf(const octomap::OcTreeKey& k) { return {k[0], k[1], k[2]}; }

TEST(MortonKey, OrdersKeysAsTheTreeVisitsTheirChildren) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> u(0, 65535);
  for (int i = 0; i < 1000; ++i) {
    const octomap::OcTreeKey k(static_cast<uint16_t>(u(rng)), static_cast<uint16_t>(u(rng)),
                               static_cast<uint16_t>(u(rng)));
    const uint64_t code = mortonOf(k);
    for (unsigned depth = 0; depth < 16; ++depth) {
      ASSERT_EQ(mortonChildAt(code, depth), octomap::computeChildIdx(k, 15 - depth));
    }
  }
}

TEST(MortonSort, OrdersAsSortingThePairs) {
  std::mt19937 rng(7);
  for (int round = 0; round < 20; ++round) {
    // Keys around a point, as a scan's: most high bits shared, many codes repeated.
    std::uniform_int_distribution<int> u(-60 * (round + 1), 60 * (round + 1));
    std::vector<std::pair<uint64_t, uint32_t>> v, tmp;
    for (uint32_t i = 0; i < 3000; ++i) {
      const octomap::OcTreeKey k(static_cast<uint16_t>(32768 + u(rng) / 4),
                                 static_cast<uint16_t>(32768 + u(rng) / 4),
                                 static_cast<uint16_t>(32768 + u(rng) / 64));
      v.emplace_back(mortonOf(k), i);
    }
    auto want = v;
    std::sort(want.begin(), want.end());
    sortByMorton(v, tmp);
    ASSERT_EQ(v, want);
  }
  std::vector<std::pair<uint64_t, uint32_t>> one{{5, 0}}, tmp;
  sortByMorton(one, tmp);
  EXPECT_EQ(one.size(), 1u);
}

TEST(FreeSpaceCaster, VisitsTheVoxelsOctomapsRayCastingVisits) {
  TravOcTree tree(0.05);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-12.0, 12.0);
  FreeSpaceCaster caster(0.05);
  std::size_t rays = 0, same = 0;
  for (int i = 0; i < 200; ++i) {
    const octomap::point3d o(float(u(rng) / 4), float(u(rng) / 4), float(u(rng) / 8));
    const octomap::point3d e(float(u(rng)), float(u(rng)), float(u(rng) / 4));
    octomap::KeyRay ray;
    ASSERT_TRUE(tree.computeRayKeys(o, e, ray));
    std::set<KeyTuple> expected;
    for (const auto& k : ray) expected.insert(tupleOf(k));
    // The box of the ray's keys, as the insertion gives it.
    const octomap::OcTreeKey ko = tree.coordToKey(o), ke = tree.coordToKey(e);
    octomap::OcTreeKey lo, hi;
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(ko[a], ke[a]);
      hi[a] = std::max(ko[a], ke[a]);
    }
    caster.begin(lo, hi);
    caster.cast(o, e);
    std::vector<KeyUpdate> got;
    caster.collect(got);
    std::set<KeyTuple> got_set;
    for (const auto& g : got) got_set.insert(tupleOf(g.key));
    // Morton order out of the caster.
    for (std::size_t j = 1; j < got.size(); ++j) ASSERT_LT(got[j - 1].morton, got[j].morton);
    ++rays;
    if (got_set == expected) ++same;
    // Rays may differ by a voxel where they pass exactly through an edge (float rounding);
    // never by more than a few voxels.
    std::vector<KeyTuple> diff;
    std::set_symmetric_difference(expected.begin(), expected.end(), got_set.begin(), got_set.end(),
                                  std::back_inserter(diff));
    EXPECT_LE(diff.size(), 2u) << "ray " << i << " of " << expected.size() << " voxels";
  }
  EXPECT_GE(same, rays * 95 / 100);
}

TEST(FreeSpaceCaster, APassOverSurfaceIsFreedOnlyByARayBelowIt) {
  TravOcTree tree(0.1);
  FreeSpaceCaster caster(0.1);
  const octomap::OcTreeKey surface_key = tree.coordToKey(2.05, 0.05, 0.05);
  // A measured surface at z = 0.08 in the voxel [0, 0.1] at x = 2.0..2.1.
  const SurfaceSource surface = [&](const octomap::OcTreeKey& lo, const octomap::OcTreeKey& hi,
                                    std::vector<SurfaceVoxel>& out) {
    for (int i = 0; i < 3; ++i) {
      if (surface_key[i] < lo[i] || surface_key[i] > hi[i]) return;
    }
    out.push_back(SurfaceVoxel{surface_key, 0.08f});
  };
  const auto freed = [&](const octomap::point3d& o, const octomap::point3d& e) {
    caster.begin(tree.coordToKey(-1.0, -1.0, -1.0), tree.coordToKey(5.0, 1.0, 1.0), surface);
    caster.cast(o, e);
    std::vector<KeyUpdate> got;
    caster.collect(got);
    return std::any_of(got.begin(), got.end(),
                       [&](const KeyUpdate& g) { return g.key == surface_key; });
  };
  // Level rays through the voxel: above the surface it is passed over, below it is cleared.
  EXPECT_FALSE(freed(octomap::point3d(0.05f, 0.05f, 0.09f), octomap::point3d(4.05f, 0.05f, 0.09f)));
  EXPECT_TRUE(freed(octomap::point3d(0.05f, 0.05f, 0.02f), octomap::point3d(4.05f, 0.05f, 0.02f)));
  // The rule's edge, a quarter of a voxel below the surface (0.055): a millimetre above it the
  // ray passes over, a millimetre below it clears the voxel.
  EXPECT_FALSE(
      freed(octomap::point3d(0.05f, 0.05f, 0.056f), octomap::point3d(4.05f, 0.05f, 0.056f)));
  EXPECT_TRUE(
      freed(octomap::point3d(0.05f, 0.05f, 0.054f), octomap::point3d(4.05f, 0.05f, 0.054f)));
}

// One rule for both insertions (the exact one asks it per ray key, the caster per crossing).
TEST(PassOverRule, ARayPassesOverASurfaceUnlessAQuarterOfAVoxelBelowIt) {
  EXPECT_TRUE(passesOver(0.08, 0.08, 0.1));
  EXPECT_TRUE(passesOver(0.2, 0.08, 0.1));
  EXPECT_TRUE(passesOver(0.0551, 0.08, 0.1));
  EXPECT_FALSE(passesOver(0.0549, 0.08, 0.1));
  EXPECT_FALSE(passesOver(-0.5, 0.08, 0.1));
  // At the edge itself it passes over, at any resolution.
  for (const double res : {0.02, 0.05, 0.1, 0.2}) {
    EXPECT_TRUE(passesOver(1.0 - 0.25 * res, 1.0, res)) << res;
    EXPECT_FALSE(passesOver(std::nextafter(1.0 - 0.25 * res, 0.0), 1.0, res)) << res;
  }
}

// The rays of a scan split between two casters (as the insertion's threads do) and merged free
// the same voxels as one caster casting them all, pass-over rule included.
TEST(FreeSpaceCaster, SplitBetweenCastersAndMergedEqualsOneCaster) {
  const double res = 0.1;
  TravOcTree tree(res);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-8.0, 8.0);
  // A measured floor at z = 0.03 over a patch: rays pass over it or clear it.
  const SurfaceSource floor = [&](const octomap::OcTreeKey& lo, const octomap::OcTreeKey& hi,
                                  std::vector<SurfaceVoxel>& out) {
    const octomap::OcTreeKey kz = tree.coordToKey(0.0, 0.0, 0.05);
    if (kz[2] < lo[2] || kz[2] > hi[2]) return;
    for (int x = lo[0]; x <= hi[0]; ++x)
      for (int y = lo[1]; y <= hi[1]; ++y)
        if ((x + y) % 3 != 0)
          out.push_back(SurfaceVoxel{
              octomap::OcTreeKey(static_cast<uint16_t>(x), static_cast<uint16_t>(y), kz[2]),
              0.03f});
  };
  const octomap::point3d o(0.12f, -0.3f, 0.6f);
  std::vector<octomap::point3d> ends;
  for (int i = 0; i < 600; ++i) {
    ends.emplace_back(float(u(rng)), float(u(rng)), float(u(rng) / 8 - 0.2));
  }
  const octomap::OcTreeKey lo = tree.coordToKey(-9.0, -9.0, -2.0),
                           hi = tree.coordToKey(9.0, 9.0, 2.0);
  FreeSpaceCaster one(res), a(res), b(res);
  one.begin(lo, hi, floor);
  a.begin(lo, hi, floor);
  b.begin(lo, hi, floor);
  for (std::size_t i = 0; i < ends.size(); ++i) {
    one.cast(o, ends[i]);
    (i < ends.size() / 3 ? a : b).cast(o, ends[i]);
  }
  a.mergeFrom(b);
  std::vector<KeyUpdate> want, got;
  one.collect(want);
  a.collect(got);
  ASSERT_GT(want.size(), 1000u);
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    ASSERT_EQ(got[i].morton, want[i].morton);
    ASSERT_EQ(got[i].key, want[i].key);
  }
  EXPECT_EQ(a.crossings(), one.crossings());
}

// A scan's batch, hits merged into the freed voxels (a hit that is also freed stays a hit), the
// same on one thread as on two or three writing runs of blocks, into an empty batch or into one
// a larger earlier batch left full.
TEST(FreeSpaceCaster, CollectIntoMergesTheHitsTheSameOnAnyThreads) {
  const double res = 0.1;
  TravOcTree tree(res);
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-12.0, 12.0);
  const octomap::point3d o(0.12f, -0.3f, 0.6f);
  const octomap::OcTreeKey lo = tree.coordToKey(-13.0, -13.0, -3.0),
                           hi = tree.coordToKey(13.0, 13.0, 3.0);
  FreeSpaceCaster caster(res);
  caster.begin(lo, hi);
  std::vector<KeyUpdate> hits;
  for (int i = 0; i < 3000; ++i) {
    const octomap::point3d end(float(u(rng)), float(u(rng)), float(u(rng) / 6));
    caster.cast(o, end);
    KeyUpdate h;
    h.key = tree.coordToKey(end);
    h.morton = mortonOf(h.key);
    h.hit = true;
    h.sample_begin = static_cast<uint32_t>(i);
    h.sample_count = 1;
    hits.push_back(h);
  }
  std::vector<KeyUpdate> freed;
  caster.collect(freed);
  // Every fifth freed voxel hit too.
  for (std::size_t i = 0; i < freed.size(); i += 5) {
    KeyUpdate h = freed[i];
    h.hit = true;
    h.sample_count = 1;
    hits.push_back(h);
  }
  std::sort(hits.begin(), hits.end(),
            [](const KeyUpdate& a, const KeyUpdate& b) { return a.morton < b.morton; });
  hits.erase(
      std::unique(hits.begin(), hits.end(),
                  [](const KeyUpdate& a, const KeyUpdate& b) { return a.morton == b.morton; }),
      hits.end());
  std::vector<KeyUpdate> want = hits;
  for (const KeyUpdate& f : freed) {
    const bool hit = std::binary_search(
        hits.begin(), hits.end(), f,
        [](const KeyUpdate& a, const KeyUpdate& b) { return a.morton < b.morton; });
    if (!hit) want.push_back(f);
  }
  std::sort(want.begin(), want.end(),
            [](const KeyUpdate& a, const KeyUpdate& b) { return a.morton < b.morton; });
  ASSERT_GT(freed.size(), 40000u);
  ASSERT_GT(want.size(), hits.size() + 30000u);
  for (unsigned threads : {1u, 2u, 3u}) {
    for (std::size_t leftover : {std::size_t{0}, want.size() + 5000}) {
      std::vector<KeyUpdate> out(leftover);
      for (KeyUpdate& x : out) x.morton = ~uint64_t{0};
      const std::size_t n = caster.collectInto(hits, out, threads);
      ASSERT_EQ(n, want.size()) << threads << " threads";
      ASSERT_GE(out.size(), n);
      for (std::size_t i = 0; i < n; ++i) {
        ASSERT_EQ(out[i].morton, want[i].morton) << threads << " threads, entry " << i;
        ASSERT_EQ(out[i].key, want[i].key);
        ASSERT_EQ(out[i].hit, want[i].hit);
        ASSERT_EQ(out[i].sample_begin, want[i].sample_begin);
      }
    }
  }
}

// The fast insertion on one and on two threads: the same tree, leaf by leaf.
TEST(FastInsertion, TheThreadCountDoesNotChangeTheMap) {
  RobotParams p = test::testParams(0.1);
  p.max_range_m = 12.0;
  TraversabilityMap one(p), two(p);
  one.setThreads(1);
  two.setThreads(2);
  for (int scan = 0; scan < 2; ++scan) {
    octomap::Pointcloud pc;
    const octomap::point3d o(0.1f + 0.4f * float(scan), 0.2f, 0.5f);
    for (int ring = 0; ring < 16; ++ring) {
      const double el = (-15.0 + 2.0 * ring) * M_PI / 180.0;
      for (int az = 0; az < 600; ++az) {
        const double a = az * 0.6 * M_PI / 180.0;
        const double dx = std::cos(el) * std::cos(a), dy = std::cos(el) * std::sin(a),
                     dz = std::sin(el);
        const double t = dz < -1e-6 ? std::min(-o.z() / dz, 15.0) : 15.0;  // floor, else far
        pc.push_back(o + octomap::point3d(float(dx * t), float(dy * t), float(dz * t)));
      }
    }
    ASSERT_TRUE(one.insertScanWorld(pc, o).isOk());
    ASSERT_TRUE(two.insertScanWorld(pc, o).isOk());
  }
  std::vector<std::tuple<KeyTuple, unsigned, float>> la, lb;
  for (auto it = one.tree().begin_leafs(); it != one.tree().end_leafs(); ++it)
    la.emplace_back(tupleOf(it.getKey()), it.getDepth(), it->getLogOdds());
  for (auto it = two.tree().begin_leafs(); it != two.tree().end_leafs(); ++it)
    lb.emplace_back(tupleOf(it.getKey()), it.getDepth(), it->getLogOdds());
  ASSERT_GT(la.size(), 500u);
  EXPECT_EQ(la, lb);
  EXPECT_EQ(one.counts().surface_voxels, two.counts().surface_voxels);
}

// A scan large enough to be shared out among the threads, with bad points all through it: the
// same counts and the same map on one, two and three threads, in the sensor frame and in the
// map frame; the counts those of the exact insertion.
TEST(FastInsertion, BadPointsAreCountedTheSameOnAnyThreads) {
  RobotParams p = test::testParams(0.1);
  p.max_range_m = 12.0;
  std::vector<std::unique_ptr<TraversabilityMap>> maps;
  for (unsigned t = 1; t <= 3; ++t) {
    maps.push_back(std::make_unique<TraversabilityMap>(p));
    maps.back()->setThreads(t);
  }
  TraversabilityMap exact(p);
  exact.setInsertionMode(InsertionMode::kExact);
  const octomap::pose6d pose(0.3, -0.2, 0.5, 0.0, 0.0, 0.4);
  octomap::Pointcloud pc;
  std::size_t nonfinite = 0, no_return = 0, refused = 0, beyond = 0;
  for (int ring = 0; ring < 16; ++ring) {
    const double el = (-15.0 + 2.0 * ring) * M_PI / 180.0;
    for (int az = 0; az < 900; ++az) {
      const int i = ring * 900 + az;
      if (i % 97 == 0) {
        pc.push_back(std::nanf(""), 1.f, 0.f);
        ++nonfinite;
        continue;
      }
      if (i % 89 == 0) {
        pc.push_back(0.f, 0.f, 0.f);
        ++no_return;
        continue;
      }
      if (i % 83 == 0) {
        pc.push_back(1e7f, 0.f, 0.f);
        ++refused;
        continue;
      }
      const double a = az * 0.4 * M_PI / 180.0;
      const double dx = std::cos(el) * std::cos(a), dy = std::cos(el) * std::sin(a),
                   dz = std::sin(el);
      double t = dz < -1e-6 ? std::min(-0.5 / dz, 15.0) : 15.0;  // the floor, else far
      if (t > p.max_range_m) ++beyond;
      pc.push_back(float(dx * t), float(dy * t), float(dz * t));
    }
  }
  for (int scan = 0; scan < 2; ++scan) {
    std::vector<ScanInsertStats> st;
    for (auto& m : maps) {
      auto r = scan == 0 ? m->insertScan(pc, pose) : m->insertScanWorld(pc, pose.trans());
      ASSERT_TRUE(r.isOk()) << r.status().message();
      st.push_back(*r);
    }
    auto re = scan == 0 ? exact.insertScan(pc, pose) : exact.insertScanWorld(pc, pose.trans());
    ASSERT_TRUE(re.isOk());
    st.push_back(*re);
    for (const ScanInsertStats& c : st) {
      EXPECT_EQ(c.points_in, pc.size());
      // In the map frame the sensor-frame zeros are no returns only when they lie at the
      // origin: here they are points at the origin of the map, a metre from the sensor.
      EXPECT_EQ(c.dropped_nonfinite, nonfinite);
      EXPECT_EQ(c.refused_out_of_range, refused);
      EXPECT_EQ(c.dropped_no_return, st[0].dropped_no_return);
      EXPECT_EQ(c.beyond_max_range, st[0].beyond_max_range);
      EXPECT_EQ(c.points_used, st[0].points_used);
    }
    if (scan == 0) {
      EXPECT_EQ(st[0].dropped_no_return, no_return);
      EXPECT_EQ(st[0].beyond_max_range, beyond);
    }
  }
  std::vector<std::tuple<KeyTuple, unsigned, float>> leaves[3];
  for (int m = 0; m < 3; ++m) {
    for (auto it = maps[m]->tree().begin_leafs(); it != maps[m]->tree().end_leafs(); ++it) {
      leaves[m].emplace_back(tupleOf(it.getKey()), it.getDepth(), it->getLogOdds());
    }
  }
  ASSERT_GT(leaves[0].size(), 500u);
  EXPECT_EQ(leaves[0], leaves[1]);
  EXPECT_EQ(leaves[0], leaves[2]);
}

// Random hits and misses, batched (on one thread, and cut into subtrees for two or three) and one
// key at a time: the same leaves, the same node count.
class TravOcTreeBatch : public ::testing::TestWithParam<unsigned> {};

TEST_P(TravOcTreeBatch, EqualsUpdatingOneKeyAtATime) {
  const unsigned threads = GetParam();
  TravOcTree batch_tree(0.1), seq_tree(0.1);
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> u(-40, 40);
  std::bernoulli_distribution hit(0.3);
  std::set<KeyTuple> all;
  for (int round = 0; round < 30; ++round) {
    std::vector<KeyUpdate> ups;
    std::vector<float> heights;
    std::set<uint64_t> seen;
    for (int i = 0; i < 9000; ++i) {
      const octomap::OcTreeKey k(static_cast<uint16_t>(32768 + u(rng)),
                                 static_cast<uint16_t>(32768 + u(rng)),
                                 static_cast<uint16_t>(32768 + u(rng) / 8));
      KeyUpdate up;
      up.key = k;
      up.morton = mortonOf(k);
      if (!seen.insert(up.morton).second) continue;
      up.hit = hit(rng);
      if (up.hit) {
        up.sample_begin = static_cast<uint32_t>(heights.size());
        up.sample_count = 1;
        heights.push_back(static_cast<float>(seq_tree.keyToCoord(k[2])));
      }
      ups.push_back(up);
      all.insert(tupleOf(k));
    }
    std::sort(ups.begin(), ups.end(),
              [](const KeyUpdate& a, const KeyUpdate& b) { return a.morton < b.morton; });
    std::vector<octomap::OcTreeKey> changed;
    std::vector<TravOcTreeNode> leaves;
    // A sensor above every sample: all seen from above, as the sequential tree takes them.
    batch_tree.applyKeyUpdates(ups, heights, 1e6f, changed, threads, &leaves);
    for (const KeyUpdate& up : ups) {
      seq_tree.updateNode(up.key, up.hit);
      if (up.hit) seq_tree.search(up.key)->addHeightSample(heights[up.sample_begin]);
    }
    // Each changed key's leaf copy is the leaf the tree holds after the batch.
    ASSERT_EQ(leaves.size(), changed.size());
    for (std::size_t i = 0; i < changed.size(); ++i) {
      const TravOcTreeNode* now = batch_tree.search(changed[i]);
      ASSERT_NE(now, nullptr);
      ASSERT_TRUE(leaves[i] == *now) << "changed key " << i;
    }
    const auto hits = static_cast<std::size_t>(
        std::count_if(ups.begin(), ups.end(), [](const KeyUpdate& x) { return x.hit; }));
    EXPECT_GE(changed.size(), hits);
    // Changes come in batch order.
    for (std::size_t i = 1; i < changed.size(); ++i) {
      ASSERT_LT(mortonOf(changed[i - 1]), mortonOf(changed[i]));
    }
  }
  EXPECT_EQ(batch_tree.size(), batch_tree.calcNumNodes());
  EXPECT_EQ(batch_tree.size(), seq_tree.size());
  for (const auto& [x, y, z] : all) {
    const octomap::OcTreeKey k(static_cast<uint16_t>(x), static_cast<uint16_t>(y),
                               static_cast<uint16_t>(z));
    const TravOcTreeNode* a = batch_tree.search(k);
    const TravOcTreeNode* b = seq_tree.search(k);
    ASSERT_NE(a, nullptr);
    ASSERT_NE(b, nullptr);
    ASSERT_FLOAT_EQ(a->getLogOdds(), b->getLogOdds());
    ASSERT_EQ(a->pointCount(), b->pointCount());
  }
  EXPECT_FLOAT_EQ(batch_tree.getRoot()->getLogOdds(), seq_tree.getRoot()->getLogOdds());
}

INSTANTIATE_TEST_SUITE_P(Threads, TravOcTreeBatch, ::testing::Values(1u, 2u, 3u));

// One scan both ways: the same occupied voxels, nearly the same free space.
TEST(FastInsertion, MatchesExactInsertionOnAScan) {
  RobotParams p = test::testParams(0.05);
  p.max_range_m = 10.0;
  TraversabilityMap fast(p), exact(p);
  exact.setInsertionMode(InsertionMode::kExact);
  octomap::Pointcloud pc;
  const octomap::point3d o(0.1f, 0.2f, 0.5f);
  for (int ring = 0; ring < 16; ++ring) {
    const double el = (-15.0 + 2.0 * ring) * M_PI / 180.0;
    for (int az = 0; az < 1800; ++az) {
      const double a = az * 0.2 * M_PI / 180.0;
      const double dx = std::cos(el) * std::cos(a), dy = std::cos(el) * std::sin(a),
                   dz = std::sin(el);
      const double t = dz < -1e-6 ? std::min(-o.z() / dz, 15.0) : 15.0;  // floor, else far
      pc.push_back(o + octomap::point3d(float(dx * t), float(dy * t), float(dz * t)));
    }
  }
  ASSERT_TRUE(fast.insertScanWorld(pc, o).isOk());
  ASSERT_TRUE(exact.insertScanWorld(pc, o).isOk());
  const MapCounts a = fast.counts(), b = exact.counts();
  EXPECT_EQ(a.occupied_voxels, b.occupied_voxels);
  EXPECT_EQ(a.surface_voxels, b.surface_voxels);
  EXPECT_EQ(a.traversable, b.traversable);
  std::size_t free_a = 0, free_b = 0;
  for (auto it = fast.tree().begin_leafs(); it != fast.tree().end_leafs(); ++it)
    if (!fast.tree().isNodeOccupied(*it)) free_a += TravOcTree::leafVolume(it.getDepth());
  for (auto it = exact.tree().begin_leafs(); it != exact.tree().end_leafs(); ++it)
    if (!exact.tree().isNodeOccupied(*it)) free_b += TravOcTree::leafVolume(it.getDepth());
  EXPECT_NEAR(double(free_a), double(free_b), 0.05 * double(free_b));
}

// Eight voxels of one aligned group, all first hit in the same scan: each keeps a leaf of its
// own with its own endpoint, both ways. (Exact insertion used to add the samples after all the
// hits, when the eight equal voxels without payload had already been pruned into one coarse
// node, which took all eight samples.)
TEST(ExactInsertion, VoxelsFirstHitTogetherKeepTheirOwnLeaves) {
  for (const InsertionMode mode : {InsertionMode::kExact, InsertionMode::kFast}) {
    TraversabilityMap map(test::testParams(0.1));
    map.setInsertionMode(mode);
    const TravOcTree& tree = map.tree();
    octomap::Pointcloud pc;
    std::vector<octomap::OcTreeKey> keys;
    for (int i = 0; i < 8; ++i) {
      const octomap::OcTreeKey k(static_cast<uint16_t>(32768 + (i & 1)),
                                 static_cast<uint16_t>(32768 + ((i >> 1) & 1)),
                                 static_cast<uint16_t>(32768 + ((i >> 2) & 1)));
      keys.push_back(k);
      pc.push_back(tree.keyToCoord(k));
    }
    ASSERT_TRUE(map.insertScanWorld(pc, octomap::point3d(0.1f, 0.1f, 2.0f)).isOk());
    for (const auto& k : keys) {
      const TravOcTreeNode* leaf = tree.search(k);
      ASSERT_NE(leaf, nullptr);
      EXPECT_NE(leaf, tree.search(k, tree.getTreeDepth() - 1))
          << "pruned into a coarse node, mode " << static_cast<int>(mode);
      EXPECT_TRUE(tree.isNodeOccupied(leaf));
      EXPECT_EQ(leaf->pointCount(), 1u) << "mode " << static_cast<int>(mode);
    }
  }
}

// Misses into leaves an earlier batch left clamped free are left out of the batch: twin maps on
// the same scans, one of which forgets those leaves before every scan (mutableTree()), hold the
// same bytes after every scan (nodes, pruning, payload) and report the same changes. The scene
// has a box that moves (its old voxels freed and their payload cleared, which lets their
// parents merge), touches that fill ground never seen, a few scans inserted exactly (OctoMap's
// own updates in between), and the sensor all over it. Also with a sensor model where one miss
// takes a voxel hit once straight to the clamp: a voxel that stops being occupied is then
// clamped free at once, and its payload, cleared after the batch, was what kept its parent from
// merging.
TEST(FastInsertion, MissesLeftOutOfTheBatchChangeNothing) {
  struct Run {
    double res;
    unsigned threads;
    bool one_miss_clamps;
  };
  for (const Run run : {Run{0.1, 1, false}, Run{0.1, 2, false}, Run{0.05, 1, false},
                        Run{0.05, 2, false}, Run{0.1, 2, true}}) {
    const double res = run.res;
    const unsigned threads = run.threads;
    RobotParams p = test::testParams(res);
    p.max_range_m = 8.0;
    // OctoMap's miss (-0.41): free space reaches the clamp in five misses, often enough in 24
    // scans for the mask to matter.
    p.prob_miss = 0.4;
    if (run.one_miss_clamps) {
      p.prob_hit = 0.55;   // +0.20 a hit
      p.prob_miss = 0.4;   // -0.41 a miss
      p.clamp_min = 0.45;  // -0.20: a voxel hit once is clamped free by one miss
    }
    TraversabilityMap kept(p), forgot(p);
    for (TraversabilityMap* m : {&kept, &forgot}) m->setThreads(threads);
    std::vector<test::Box> boxes = {{1.0, 1.6, -0.5, 0.5, 0, 0.6},
                                    {-2.0, -1.0, 1.0, 2.5, 0, 0.12},
                                    {-1.0, 1.0, -3.0, -2.6, 0.25, 0.35}};
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    std::size_t left_out = 0, freed = 0;
    const int scans = res > 0.07 ? 30 : 16;
    for (int scan = 0; scan < scans; ++scan) {
      const InsertionMode mode =
          scan == 9 || scan == 10 ? InsertionMode::kExact : InsertionMode::kFast;
      for (TraversabilityMap* m : {&kept, &forgot}) m->setInsertionMode(mode);
      if (scan % 5 == 4) {  // the box moves on: its voxels are freed by the next scans
        boxes[0].x0 += 0.5;
        boxes[0].x1 += 0.5;
      }
      const octomap::point3d o(static_cast<float>(u(rng)), static_cast<float>(u(rng)),
                               0.5f + 0.1f * static_cast<float>(scan % 3));
      std::mt19937 rng_scan(static_cast<unsigned>(scan));
      const octomap::Pointcloud pc = test::castScan(o, boxes, rng_scan, p.max_range_m);
      auto a = kept.insertScanWorld(pc, o);
      forgot.mutableTree();
      auto b = forgot.insertScanWorld(pc, o);
      ASSERT_TRUE(a.isOk() && b.isOk());
      EXPECT_EQ(a->voxels_changed, b->voxels_changed) << "scan " << scan;
      EXPECT_EQ(a->voxels_recomputed, b->voxels_recomputed) << "scan " << scan;
      EXPECT_EQ(a->voxels_freed, b->voxels_freed) << "scan " << scan;
      EXPECT_EQ(b->misses_left_out, 0u);
      left_out += a->misses_left_out;
      freed += a->voxels_freed;
      if (scan % 10 == 7) {
        std::vector<TouchObservation> touches;
        for (double x = -0.5; x <= 0.5; x += 0.05) touches.push_back({x, 0.3, 0.01, 1.0});
        touches.push_back({4.5, 4.5, 0.0, 1.0});  // where no ground was seen: filled in
        touches.push_back({u(rng), u(rng), 0.0, 1.0});
        for (TraversabilityMap* m : {&kept, &forgot}) ASSERT_TRUE(m->applyTouches(touches).isOk());
      }
      ASSERT_TRUE(kept.tree().serialize() == forgot.tree().serialize())
          << "res " << res << ", " << threads << " thread(s), scan " << scan;
    }
    // The sensor frees again what it has freed before (each voxel takes several misses to
    // reach the clamp, at random places all the more).
    EXPECT_GT(left_out, freed / 30) << "res " << res;
  }
}

}  // namespace
}  // namespace octotrav
