#include <gtest/gtest.h>

#include <tuple>
#include <vector>

#include "octree_trav/DirtyCells.h"

namespace octotrav {
namespace {

using Mark = std::tuple<int, int, int, int, int>;  // cx, cy, lo, hi, dist

std::vector<Mark> marks(const DirtyCells& d) {
  std::vector<Mark> out;
  d.forEach([&](int cx, int cy, const DirtyCells::Range& r) {
    out.emplace_back(cx, cy, r.lo, r.hi, r.dist);
  });
  return out;
}

TEST(DirtyCells, MergesMarksOfACellAndListsTilesThenRowsInOrder) {
  DirtyCells d;
  d.add(70, 1, 10, 12, 5);  // tile (1, 0)
  d.add(3, 64, 0, 1, 9);    // tile (0, 1)
  d.add(5, 2, 7, 9, 4);     // tile (0, 0), row 2
  d.add(63, 1, 3, 3, 8);    // tile (0, 0), row 1
  d.add(5, 2, 2, 8, 6);     // the same cell again: range widened, distance kept at its least
  const std::vector<Mark> expected = {Mark{63, 1, 3, 3, 8}, Mark{5, 2, 2, 9, 4},
                                      Mark{70, 1, 10, 12, 5}, Mark{3, 64, 0, 1, 9}};
  EXPECT_EQ(marks(d), expected);
}

TEST(DirtyCells, IgnoresCellsOutsideTheKeyRange) {
  DirtyCells d;
  d.add(-1, 5, 0, 1, 0);
  d.add(5, -1, 0, 1, 0);
  d.add(1 << DirtyCells::kSideBits, 5, 0, 1, 0);
  d.add(5, 1 << DirtyCells::kSideBits, 0, 1, 0);
  d.add((1 << DirtyCells::kSideBits) - 1, (1 << DirtyCells::kSideBits) - 1, 4, 5, 1);
  const std::vector<Mark> expected = {Mark{8191, 8191, 4, 5, 1}};
  EXPECT_EQ(marks(d), expected);
}

TEST(DirtyCells, ClearForgetsEveryMarkAndTheTilesAreReused) {
  DirtyCells d;
  for (int i = 0; i < 20; ++i) d.add(i * 100, i * 37, i, i + 1, i);
  EXPECT_EQ(marks(d).size(), 20u);
  d.clear();
  EXPECT_TRUE(marks(d).empty());
  // A reused tile starts empty: no mark of the last round shows through.
  d.add(100, 37, 50, 60, 2);
  const std::vector<Mark> expected = {Mark{100, 37, 50, 60, 2}};
  EXPECT_EQ(marks(d), expected);
}

}  // namespace
}  // namespace octotrav
