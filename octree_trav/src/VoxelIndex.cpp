#include "octree_trav/VoxelIndex.h"

namespace octotrav {

void VoxelIndex::upsert(const IndexedVoxel& v) {
  Cell& c = cells_.findOrCreate(v.kx >> kCellBits, v.ky >> kCellBits);
  const int col = columnOf(v.kx, v.ky);
  auto b = c.voxels.begin() + c.begin[col];
  auto e = c.voxels.begin() + c.begin[col + 1];
  auto it = std::lower_bound(b, e, v.kz, [](const IndexedVoxel& a, int z) { return a.kz < z; });
  if (it != e && it->kz == v.kz) {
    *it = v;
    return;
  }
  c.kz.insert(c.kz.begin() + (it - c.voxels.begin()), v.kz);
  c.voxels.insert(it, v);
  for (int k = col + 1; k <= kCellColumns; ++k) ++c.begin[k];
  c.columns |= uint64_t{1} << col;
  c.levels |= levelBit(v.kz);
  ++size_;
}

bool VoxelIndex::erase(const octomap::OcTreeKey& key) {
  const int cx = key[0] >> kCellBits, cy = key[1] >> kCellBits;
  Cell* cp = cells_.find(cx, cy);
  if (!cp) return false;
  Cell& c = *cp;
  const int col = columnOf(key[0], key[1]);
  auto b = c.voxels.begin() + c.begin[col];
  auto e = c.voxels.begin() + c.begin[col + 1];
  auto it = std::lower_bound(b, e, static_cast<int>(key[2]),
                             [](const IndexedVoxel& a, int z) { return a.kz < z; });
  if (it == e || it->kz != key[2]) return false;
  c.kz.erase(c.kz.begin() + (it - c.voxels.begin()));
  c.voxels.erase(it);
  for (int k = col + 1; k <= kCellColumns; ++k) --c.begin[k];
  if (c.begin[col] == c.begin[col + 1]) c.columns &= ~(uint64_t{1} << col);
  refreshLevels(c);
  --size_;
  if (c.voxels.empty()) cells_.erase(cx, cy);
  return true;
}

const IndexedVoxel* VoxelIndex::find(const octomap::OcTreeKey& key) const {
  const Cell* c = cell(key[0] >> kCellBits, key[1] >> kCellBits);
  if (!c) return nullptr;
  const IndexedVoxel *b, *e;
  columnRange(*c, columnOf(key[0], key[1]), key[2], key[2], b, e);
  return b != e ? b : nullptr;
}

}  // namespace octotrav
