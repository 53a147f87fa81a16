#include "octree_trav/VoxelIndex.h"

namespace octotrav {

void VoxelIndex::upsert(const IndexedVoxel& v) {
  auto& c = cells_[cellKey(v.kx >> kCellBits, v.ky >> kCellBits)];
  auto it = std::lower_bound(c.begin(), c.end(), v, less);
  if (it != c.end() && it->kx == v.kx && it->ky == v.ky && it->kz == v.kz) {
    *it = v;
    return;
  }
  c.insert(it, v);
  ++size_;
}

bool VoxelIndex::erase(const octomap::OcTreeKey& key) {
  auto cit = cells_.find(cellKey(key[0] >> kCellBits, key[1] >> kCellBits));
  if (cit == cells_.end()) return false;
  auto& c = cit->second;
  IndexedVoxel probe;
  probe.kx = key[0];
  probe.ky = key[1];
  probe.kz = key[2];
  auto it = std::lower_bound(c.begin(), c.end(), probe, less);
  if (it == c.end() || it->kx != key[0] || it->ky != key[1] || it->kz != key[2]) return false;
  c.erase(it);
  --size_;
  if (c.empty()) cells_.erase(cit);
  return true;
}

const IndexedVoxel* VoxelIndex::find(const octomap::OcTreeKey& key) const {
  const std::vector<IndexedVoxel>* c = cell(key[0] >> kCellBits, key[1] >> kCellBits);
  if (!c) return nullptr;
  IndexedVoxel probe;
  probe.kx = key[0];
  probe.ky = key[1];
  probe.kz = key[2];
  auto it = std::lower_bound(c->begin(), c->end(), probe, less);
  if (it == c->end() || it->kx != key[0] || it->ky != key[1] || it->kz != key[2]) return nullptr;
  return &*it;
}

}  // namespace octotrav
