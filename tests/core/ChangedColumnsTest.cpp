#include "octree_trav/ChangedColumns.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace octotrav {
namespace {

bool bruteDisc(const std::vector<octomap::OcTreeKey>& changed, int kx, int ky, int r) {
  for (const auto& k : changed) {
    const int dx = k[0] - kx, dy = k[1] - ky;
    if (dx * dx + dy * dy <= r * r) return true;
  }
  return false;
}

std::vector<octomap::OcTreeKey> randomColumns(std::mt19937& rng, int n, int x0, int y0, int span) {
  std::uniform_int_distribution<int> d(0, span - 1), z(32000, 33000);
  std::vector<octomap::OcTreeKey> keys;
  for (int i = 0; i < n; ++i) {
    keys.emplace_back(static_cast<uint16_t>(x0 + d(rng)), static_cast<uint16_t>(y0 + d(rng)),
                      static_cast<uint16_t>(z(rng)));
  }
  return keys;
}

// The kept disc answers as the row-by-row test does, at every column around the changes
// (beyond the box's edges too), for radii across a word of the bitmap and past it.
TEST(ChangedColumnsTest, KeptDiscAnswersAsTheDiscDoes) {
  std::mt19937 rng(7);
  for (const int r : {0, 1, 4, 7, 31, 40, 70}) {
    for (const int n : {1, 5, 60}) {
      const auto changed = randomColumns(rng, n, 32700, 32600, 90);
      const ChangedColumns kept(changed, r);
      const ChangedColumns plain(changed);
      for (int ky = 32600 - r - 3; ky < 32600 + 90 + r + 3; ++ky) {
        for (int kx = 32700 - r - 3; kx < 32700 + 90 + r + 3; ++kx) {
          const bool want = bruteDisc(changed, kx, ky, r);
          ASSERT_EQ(kept.anyWithinDisc(kx, ky, r), want) << "r " << r << " at " << kx << ", " << ky;
          ASSERT_EQ(plain.anyWithinDisc(kx, ky, r), want)
              << "r " << r << " at " << kx << ", " << ky;
        }
      }
      // Other radii still go through the summed-area table.
      for (int i = 0; i < 200; ++i) {
        const int kx = 32650 + static_cast<int>(rng() % 190),
                  ky = 32550 + static_cast<int>(rng() % 190);
        ASSERT_EQ(kept.anyWithinDisc(kx, ky, r + 3), bruteDisc(changed, kx, ky, r + 3));
      }
    }
  }
}

TEST(ChangedColumnsTest, NothingChangedFindsNothing) {
  const ChangedColumns none({}, 4);
  EXPECT_FALSE(none.anyWithinDisc(32768, 32768, 4));
  EXPECT_FALSE(none.anyWithin(32768, 32768, 100));
}

// A box too large for one bin per column is binned: no bitmap then, and the answers may only
// err towards yes.
TEST(ChangedColumnsTest, BinnedBoxNeverAnswersNoWrongly) {
  std::mt19937 rng(11);
  auto changed = randomColumns(rng, 40, 1000, 1000, 100);
  changed.emplace_back(60000, 60000, 32768);
  const ChangedColumns cols(changed, 4);
  for (int i = 0; i < 2000; ++i) {
    const int kx = 990 + static_cast<int>(rng() % 130), ky = 990 + static_cast<int>(rng() % 130);
    if (bruteDisc(changed, kx, ky, 4)) {
      EXPECT_TRUE(cols.anyWithinDisc(kx, ky, 4));
    }
  }
  EXPECT_TRUE(cols.anyWithinDisc(60002, 60001, 4));
}

}  // namespace
}  // namespace octotrav
