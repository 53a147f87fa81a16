#pragma once

// OcTreeKey.h is not self-contained: it needs these first.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>

#include <array>
#include <cstdint>
#include <vector>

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

  /// A column whose lowest level went down: from `before` (kNone: first seen) to `after`.
  struct Lowered {
    uint16_t kx, ky, before, after;
  };

  /// A ray crossed voxel k as free space. Appends to `lowered` when the column's level falls.
  void note(const octomap::OcTreeKey& k, std::vector<Lowered>* lowered) {
    uint16_t& d = grid_.findOrCreate(k[0] >> kBlockBits, k[1] >> kBlockBits).lowest[columnOf(k)];
    if (k[2] >= d) return;
    if (lowered) lowered->push_back(Lowered{k[0], k[1], d, k[2]});
    d = k[2];
  }
  /// Sets the level of column (kx, ky) (a column whose lowest free voxel became occupied).
  void set(int kx, int ky, uint16_t level) {
    grid_.findOrCreate(kx >> kBlockBits, ky >> kBlockBits)
        .lowest[static_cast<std::size_t>(((ky & 7) << 3) | (kx & 7))] = level;
  }
  /// The lowest level crossed in column (kx, ky), kNone when none.
  uint16_t lowest(int kx, int ky) const {
    const Block* b = grid_.find(kx >> kBlockBits, ky >> kBlockBits);
    return b ? b->lowest[static_cast<std::size_t>(((ky & 7) << 3) | (kx & 7))] : kNone;
  }
  void clear() { grid_.clear(); }
  /// Bytes held by the blocks (128 each, one per 8 x 8 columns seen).
  std::size_t memoryBytes() const { return grid_.size() * sizeof(Block); }

 private:
  static constexpr int kBlockBits = 3;  // blocks of 8 x 8 columns, as the index's cells
  struct Block {
    Block() { lowest.fill(kNone); }
    std::array<uint16_t, 64> lowest;
  };
  static std::size_t columnOf(const octomap::OcTreeKey& k) {
    return static_cast<std::size_t>(((k[1] & 7) << 3) | (k[0] & 7));
  }
  SparseCellGrid<Block> grid_;
};

}  // namespace octotrav
