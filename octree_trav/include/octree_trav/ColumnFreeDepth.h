#pragma once

// OcTreeKey.h is not self-contained: it needs these first.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>

#include <array>

#include "octree_trav/SparseCellGrid.h"

namespace octotrav {

/// For every column of the map, the lowest level a LiDAR ray has crossed as free space: how deep
/// the sensor has seen into the column. The estimator asks it where no voxel answers in a
/// footprint column: a ray that went below a voxel's step limit there saw that no ground lies
/// within the step (an observed drop, docs/traversability.md). It only ever goes down (a ray
/// seen is seen); a load or a full recomputation rebuilds it from the tree's free leaves.
class ColumnFreeDepth {
 public:
  static constexpr uint16_t kNone = 0xFFFF;  ///< no ray crossed the column

  /// A ray crossed voxel k as free space: the column's level falls to k's if it was higher.
  /// Returns the level before.
  uint16_t lower(const octomap::OcTreeKey& k) {
    uint16_t& d =
        grid_.findOrCreate(k[0] >> kBlockBits, k[1] >> kBlockBits).lowest[columnOf(k[0], k[1])];
    const uint16_t before = d;
    if (k[2] < d) d = k[2];
    return before;
  }
  /// Sets the level of column (kx, ky) (a column whose lowest free voxel became occupied).
  void set(int kx, int ky, uint16_t level) {
    grid_.findOrCreate(kx >> kBlockBits, ky >> kBlockBits).lowest[columnOf(kx, ky)] = level;
  }
  /// The lowest level crossed in column (kx, ky), kNone when none.
  uint16_t lowest(int kx, int ky) const {
    const Block* b = grid_.find(kx >> kBlockBits, ky >> kBlockBits);
    return b ? b->lowest[columnOf(kx, ky)] : kNone;
  }
  void clear() { grid_.clear(); }

 private:
  static constexpr int kBlockBits = 3;  // blocks of 8 x 8 columns, as the index's cells
  struct Block {
    Block() { lowest.fill(kNone); }
    std::array<uint16_t, 64> lowest;
  };
  static std::size_t columnOf(int kx, int ky) {
    return static_cast<std::size_t>(((ky & 7) << 3) | (kx & 7));
  }
  SparseCellGrid<Block> grid_;
};

}  // namespace octotrav
