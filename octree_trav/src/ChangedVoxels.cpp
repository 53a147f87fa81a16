#include "octree_trav/ChangedVoxels.h"

#include <algorithm>
#include <climits>

namespace octotrav {

void ChangedVoxels::clear() {
  changes_.clear();
  keys_.clear();
  begin_.clear();
  faces_.clear();
  has_faces_ = false;
  cx0_ = cy0_ = w_ = h_ = 0;
}

void ChangedVoxels::assign(std::vector<VoxelChange> changes) {
  clear();
  if (changes.empty()) return;
  const int b = VoxelIndex::kCellBits;
  int x0 = INT_MAX, y0 = INT_MAX, x1 = INT_MIN, y1 = INT_MIN;
  for (const VoxelChange& c : changes) {
    const IndexedVoxel& v = c.either();
    x0 = std::min(x0, v.kx >> b);
    x1 = std::max(x1, v.kx >> b);
    y0 = std::min(y0, v.ky >> b);
    y1 = std::max(y1, v.ky >> b);
  }
  cx0_ = x0;
  cy0_ = y0;
  w_ = x1 - x0 + 1;
  h_ = y1 - y0 + 1;
  // A counting sort by cell. The last row's end is one past the box, so that a row's cell c
  // ends at begin_[c + 1] for every c.
  const std::size_t cells = static_cast<std::size_t>(w_) * h_;
  begin_.assign(cells + 1, 0u);
  const auto cellOf = [&](const VoxelChange& c) {
    const IndexedVoxel& v = c.either();
    return static_cast<std::size_t>((v.ky >> b) - cy0_) * w_ +
           static_cast<std::size_t>((v.kx >> b) - cx0_);
  };
  for (const VoxelChange& c : changes) ++begin_[cellOf(c) + 1];
  for (std::size_t k = 1; k <= cells; ++k) begin_[k] += begin_[k - 1];
  changes_.resize(changes.size());
  std::vector<uint32_t> at(begin_.begin(), begin_.end() - 1);
  keys_.resize(changes.size());
  for (VoxelChange& c : changes) {
    const uint32_t i = at[cellOf(c)]++;
    changes_[i] = c;
    const IndexedVoxel& v = c.either();
    keys_[i] = Key{v.kx, v.ky, v.kz};
  }
}

}  // namespace octotrav
