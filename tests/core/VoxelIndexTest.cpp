#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <tuple>
#include <vector>

#include "octree_trav/VoxelIndex.h"

namespace octotrav {
namespace {

using Key3 = std::tuple<int, int, int>;

IndexedVoxel voxelAt(int kx, int ky, int kz) {
  IndexedVoxel v;
  v.kx = static_cast<uint16_t>(kx);
  v.ky = static_cast<uint16_t>(ky);
  v.kz = static_cast<uint16_t>(kz);
  return v;
}

// A random cloud of voxels around (1000, 1000, 500), crossing cell boundaries, with some tall
// columns (longer than the short linear scan of a column).
struct RandomIndex {
  VoxelIndex index;
  std::set<Key3> keys;
  explicit RandomIndex(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> xy(980, 1020), z(490, 510);
    for (int i = 0; i < 4000; ++i) add(xy(rng), xy(rng), z(rng));
    for (int kz = 480; kz < 520; ++kz) add(1001, 999, kz);
  }
  void add(int x, int y, int z) {
    index.upsert(voxelAt(x, y, z));
    keys.insert({x, y, z});
  }
};

std::vector<Key3> bruteDisc(const std::set<Key3>& keys, int kx, int ky, int d2_max, int d2_min,
                            int kz_lo, int kz_hi) {
  std::vector<Key3> out;
  for (const auto& [x, y, z] : keys) {
    const int d2 = (x - kx) * (x - kx) + (y - ky) * (y - ky);
    if (d2 <= d2_max && d2 > d2_min && z >= kz_lo && z <= kz_hi) out.emplace_back(x, y, z);
  }
  return out;
}

TEST(VoxelIndex, FindUpsertEraseKeepEveryColumnSorted) {
  RandomIndex r(1);
  EXPECT_EQ(r.index.size(), r.keys.size());
  for (const auto& [x, y, z] : r.keys) {
    const IndexedVoxel* v = r.index.find(octomap::OcTreeKey(x, y, z));
    ASSERT_NE(v, nullptr);
    EXPECT_EQ(v->kx, x);
    EXPECT_EQ(v->ky, y);
    EXPECT_EQ(v->kz, z);
  }
  EXPECT_EQ(r.index.find(octomap::OcTreeKey(1001, 999, 520)), nullptr);
  // Erase half, then every column still reads bottom up and finds exactly what is left.
  std::set<Key3> left;
  int i = 0;
  for (const auto& k : r.keys) {
    const auto& [x, y, z] = k;
    if (i++ % 2) {
      EXPECT_TRUE(r.index.erase(octomap::OcTreeKey(x, y, z)));
    } else {
      left.insert(k);
    }
  }
  EXPECT_FALSE(r.index.erase(octomap::OcTreeKey(1, 1, 1)));
  EXPECT_EQ(r.index.size(), left.size());
  std::set<Key3> seen;
  r.index.forEach([&](const IndexedVoxel& v) { seen.insert({v.kx, v.ky, v.kz}); });
  EXPECT_EQ(seen, left);
  int last = -1;
  r.index.forEachInColumn(1001, 999, 0, 65535, [&](const IndexedVoxel& v) {
    EXPECT_GT(static_cast<int>(v.kz), last);
    last = v.kz;
  });
}

TEST(VoxelIndex, DiscAndAnnulusEqualBruteForce) {
  RandomIndex r(2);
  // 0.35 / 0.05 is 6.999...: the disc must still hold the columns at distance 7 on the axes.
  for (double r_vox : {0.0, 1.0, 2.5, 0.35 / 0.05, 8.0, 14.0, 20.0}) {
    for (int c = 0; c < 12; ++c) {
      const int kx = 990 + 2 * c, ky = 1010 - 3 * c;
      const int kz_lo = 495 - c, kz_hi = 505 + (c % 3);
      const int d2_max = VoxelIndex::discD2(r_vox);
      for (int d2_min : {-1, d2_max / 4, d2_max - 1}) {
        std::vector<Key3> got;
        r.index.forEachInDisc(
            kx, ky, r_vox, kz_lo, kz_hi,
            [&](const IndexedVoxel& v) { got.emplace_back(v.kx, v.ky, v.kz); }, d2_min);
        std::vector<Key3> want = bruteDisc(r.keys, kx, ky, d2_max, d2_min, kz_lo, kz_hi);
        std::sort(got.begin(), got.end());
        EXPECT_EQ(got, want) << "r " << r_vox << " centre " << kx << "," << ky << " d2_min "
                             << d2_min;
      }
    }
  }
  EXPECT_EQ(VoxelIndex::discD2(0.35 / 0.05), 49);
  EXPECT_EQ(VoxelIndex::isqrt(49), 7);
  EXPECT_EQ(VoxelIndex::isqrt(48), 6);
  EXPECT_EQ(VoxelIndex::isqrt(0), 0);
}

TEST(VoxelIndex, CellVisitsEachVoxelOnceInTheKzRange) {
  RandomIndex r(3);
  const int cx = 1000 >> VoxelIndex::kCellBits, cy = 1000 >> VoxelIndex::kCellBits;
  std::vector<Key3> got;
  r.index.forEachInCell(cx, cy, 498, 503,
                        [&](const IndexedVoxel& v) { got.emplace_back(v.kx, v.ky, v.kz); });
  std::vector<Key3> want;
  for (const auto& [x, y, z] : r.keys) {
    if ((x >> VoxelIndex::kCellBits) == cx && (y >> VoxelIndex::kCellBits) == cy && z >= 498 &&
        z <= 503)
      want.emplace_back(x, y, z);
  }
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, want);
}

// The estimator's floating-point sums depend on the order it is handed voxels in, so the order is
// part of the contract: cells by (cy, cx), then rows, then columns, then kz, whatever the
// update history; the column walk hands out the same voxels in the same order.
TEST(VoxelIndex, DiscOrderIsCanonicalAndTheColumnWalkMatchesIt) {
  RandomIndex r(4);
  const int kx = 1003, ky = 997, kz_lo = 492, kz_hi = 508;
  for (double r_vox : {0.35 / 0.05, 14.0}) {
    std::vector<Key3> got;
    r.index.forEachInDisc(kx, ky, r_vox, kz_lo, kz_hi,
                          [&](const IndexedVoxel& v) { got.emplace_back(v.kx, v.ky, v.kz); });
    std::vector<Key3> want = bruteDisc(r.keys, kx, ky, VoxelIndex::discD2(r_vox), -1, kz_lo, kz_hi);
    const auto order = [](const Key3& a) {
      const auto& [x, y, z] = a;
      return std::make_tuple(y >> VoxelIndex::kCellBits, x >> VoxelIndex::kCellBits, y, x, z);
    };
    std::sort(want.begin(), want.end(),
              [&](const Key3& a, const Key3& b) { return order(a) < order(b); });
    EXPECT_EQ(got, want) << "r " << r_vox;
    std::vector<Key3> by_column;
    r.index.forEachColumnInDisc(kx, ky, r_vox, kz_lo, kz_hi,
                                [&](int dx, int dy, const IndexedVoxel* b, const IndexedVoxel* e) {
                                  ASSERT_NE(b, e)
                                      << "a column with nothing in range is not handed out";
                                  for (; b != e; ++b) {
                                    EXPECT_EQ(b->kx - kx, dx);
                                    EXPECT_EQ(b->ky - ky, dy);
                                    by_column.emplace_back(b->kx, b->ky, b->kz);
                                  }
                                });
    EXPECT_EQ(by_column, got) << "r " << r_vox;
  }
}

// Cells live in a two-level table over the whole key range: its corners, its tile edges, and
// tiles that empty and fill again.
TEST(VoxelIndex, CellsAtTheEdgesOfTheKeyRangeAndOfTilesComeAndGo) {
  VoxelIndex index;
  const std::vector<Key3> keys = {{0, 0, 0},       {65535, 65535, 65535}, {0, 65535, 7},
                                  {65535, 0, 9},   {511, 511, 100},       {512, 511, 100},
                                  {511, 512, 100}, {512, 512, 101}};
  for (const auto& [x, y, z] : keys) index.upsert(voxelAt(x, y, z));
  EXPECT_EQ(index.size(), keys.size());
  for (const auto& [x, y, z] : keys) {
    const IndexedVoxel* v = index.find(octomap::OcTreeKey(x, y, z));
    ASSERT_NE(v, nullptr) << x << "," << y << "," << z;
    EXPECT_EQ(v->kx, x);
    EXPECT_EQ(v->ky, y);
  }
  // A disc across the four tiles that meet at (512, 512) sees the four voxels there.
  int n = 0;
  index.forEachInDisc(511, 511, 2.0, 0, 65535, [&](const IndexedVoxel&) { ++n; });
  EXPECT_EQ(n, 4);
  // A disc at the corner of the key range clips, and finds its voxel.
  n = 0;
  index.forEachInDisc(65535, 65535, 30.0, 65000, 65535, [&](const IndexedVoxel&) { ++n; });
  EXPECT_EQ(n, 1);
  for (const auto& [x, y, z] : keys) EXPECT_TRUE(index.erase(octomap::OcTreeKey(x, y, z)));
  EXPECT_EQ(index.size(), 0u);
  for (const auto& [x, y, z] : keys) EXPECT_EQ(index.find(octomap::OcTreeKey(x, y, z)), nullptr);
  index.forEach([&](const IndexedVoxel&) { ADD_FAILURE() << "the index is empty"; });
  index.upsert(voxelAt(512, 512, 101));
  EXPECT_NE(index.find(octomap::OcTreeKey(512, 512, 101)), nullptr);
  EXPECT_EQ(index.size(), 1u);
}

// Cells skipped by the heights they hold: two storeys 60 levels apart, and storeys 512 levels
// apart (the same level bit), read at each height; after the upper storey is erased, nothing is
// read there and the lower storey is read as before.
TEST(VoxelIndex, ReadsAtOneStoreySeeThatStoreyOnly) {
  for (int gap : {60, 512}) {
    VoxelIndex index;
    std::set<Key3> keys;
    for (int x = 980; x < 1020; ++x) {
      for (int y = 990; y < 1010; y += (x % 3 == 0) ? 1 : 4) {
        for (int z : {500, 500 + gap}) {
          index.upsert(voxelAt(x, y, z));
          keys.insert({x, y, z});
        }
      }
    }
    const auto read = [&](int kz_lo, int kz_hi) {
      std::vector<Key3> got;
      index.forEachInDisc(1000, 1000, 25.0, kz_lo, kz_hi,
                          [&](const IndexedVoxel& v) { got.emplace_back(v.kx, v.ky, v.kz); });
      std::sort(got.begin(), got.end());
      return got;
    };
    for (int base : {500, 500 + gap}) {
      EXPECT_EQ(read(base - 8, base + 11),
                bruteDisc(keys, 1000, 1000, 625, -1, base - 8, base + 11))
          << "gap " << gap << " at " << base;
    }
    for (const auto& [x, y, z] : std::set<Key3>(keys)) {
      if (z != 500 + gap) continue;
      ASSERT_TRUE(index.erase(octomap::OcTreeKey(x, y, z)));
      keys.erase({x, y, z});
    }
    EXPECT_TRUE(read(500 + gap - 8, 500 + gap + 11).empty()) << "gap " << gap;
    EXPECT_EQ(read(492, 511), bruteDisc(keys, 1000, 1000, 625, -1, 492, 511)) << "gap " << gap;
    std::size_t in_cell = 0;
    index.forEachInCell(1000 >> VoxelIndex::kCellBits, 1000 >> VoxelIndex::kCellBits, 400, 700,
                        [&](const IndexedVoxel&) { ++in_cell; });
    EXPECT_GT(in_cell, 0u);
  }
}

}  // namespace
}  // namespace octotrav
