#include "octree_trav/ChangedColumns.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace octotrav {
namespace {

bool bruteDisc(const std::vector<octomap::OcTreeKey>& changed, int kx, int ky, int d2_max) {
  for (const auto& k : changed) {
    const int64_t dx = k[0] - kx, dy = k[1] - ky;  // across the key range: past 32 bits
    if (dx * dx + dy * dy <= d2_max) return true;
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

// The kept disc answers as the brute-force disc does, at every column around the changes (beyond
// the box's edges too), for discs across a word of the bitmap and past it, their squared radii
// squares or not (0.35 m at 0.1 m reads to 12, not 16); other radii, row by row, as well.
TEST(ChangedColumnsTest, KeptDiscAnswersAsTheDiscDoes) {
  std::mt19937 rng(7);
  for (const int d2 : {0, 1, 2, 12, 16, 49, 50, 961, 1000, 4900}) {
    for (const int n : {1, 5, 60}) {
      const auto changed = randomColumns(rng, n, 32700, 32600, 90);
      const ChangedColumns kept(changed, d2);
      const int r = static_cast<int>(std::sqrt(static_cast<double>(d2))) + 1;
      for (int ky = 32600 - r - 3; ky < 32600 + 90 + r + 3; ++ky) {
        for (int kx = 32700 - r - 3; kx < 32700 + 90 + r + 3; ++kx) {
          ASSERT_EQ(kept.anyWithinKeptDisc(kx, ky), bruteDisc(changed, kx, ky, d2))
              << "d2 " << d2 << " at " << kx << ", " << ky;
          ASSERT_EQ(kept.anyWithinDisc(kx, ky, r), bruteDisc(changed, kx, ky, r * r))
              << "r " << r << " at " << kx << ", " << ky;
        }
      }
    }
  }
}

TEST(ChangedColumnsTest, NothingChangedFindsNothing) {
  const ChangedColumns none({}, 16);
  EXPECT_FALSE(none.anyWithinKeptDisc(32768, 32768));
  EXPECT_FALSE(none.anyWithinDisc(32768, 32768, 4));
  EXPECT_FALSE(none.anyWithin(32768, 32768, 100));
}

// A box too large for one bin per column is binned: no bitmap then, and the answers may only
// err towards yes.
TEST(ChangedColumnsTest, BinnedBoxNeverAnswersNoWrongly) {
  std::mt19937 rng(11);
  auto changed = randomColumns(rng, 40, 1000, 1000, 100);
  changed.emplace_back(60000, 60000, 32768);
  const ChangedColumns cols(changed, 12);
  for (int i = 0; i < 2000; ++i) {
    const int kx = 990 + static_cast<int>(rng() % 130), ky = 990 + static_cast<int>(rng() % 130);
    if (bruteDisc(changed, kx, ky, 12)) {
      EXPECT_TRUE(cols.anyWithinKeptDisc(kx, ky));
    }
    if (bruteDisc(changed, kx, ky, 16)) {
      EXPECT_TRUE(cols.anyWithinDisc(kx, ky, 4));
    }
  }
  EXPECT_TRUE(cols.anyWithinKeptDisc(60002, 60001));
  EXPECT_TRUE(cols.anyWithinDisc(60002, 60001, 4));
}

}  // namespace
}  // namespace octotrav
