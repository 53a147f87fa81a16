#pragma once

// OcTreeKey.h is not self-contained: it needs these first.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace octotrav {

/// One occupied leaf voxel as the estimator sees it.
struct IndexedVoxel {
  uint16_t kx = 0, ky = 0, kz = 0;
  uint16_t n = 0;           ///< LiDAR endpoints in the voxel
  float z = 0.f;            ///< height used for geometry [m]: endpoint mean, else the centre
  uint8_t flags = 0;        ///< VoxelFlag bits of the node (kFlagSurface kept current here)
  uint8_t touches = 0;      ///< tactile touch count
  uint16_t t_q = 0xFFFF;    ///< quantised score, as in the node
  uint16_t reach = 0xFFFF;  ///< support radius of the last estimate [voxel edges, rounded up]:
                            ///< changes farther away cannot change it (0xFFFF: not estimated)
  float sigma2 = 0.f;       ///< variance, as in the node (NaN when not a surface voxel)

  bool surface() const { return flags & 0x02; }

  octomap::OcTreeKey key() const { return octomap::OcTreeKey(kx, ky, kz); }
};

/// A spatial index of the occupied leaf voxels of the tree, in cells of 8 x 8 columns, each cell
/// a vector sorted by (kz, ky, kx). It is derived data: rebuilt from the tree on load, kept in
/// step with it after each change. Iteration order is canonical (cells by (cy, cx), voxels in
/// cell order), so every computation over it is deterministic whatever the update history.
class VoxelIndex {
 public:
  static constexpr int kCellBits = 3;

  void clear() {
    cells_.clear();
    size_ = 0;
  }
  std::size_t size() const { return size_; }

  /// Inserts or replaces the voxel at v's key.
  void upsert(const IndexedVoxel& v);
  /// Removes the voxel at key; returns whether it was there.
  bool erase(const octomap::OcTreeKey& key);
  const IndexedVoxel* find(const octomap::OcTreeKey& key) const;
  IndexedVoxel* findMutable(const octomap::OcTreeKey& key) {
    return const_cast<IndexedVoxel*>(static_cast<const VoxelIndex*>(this)->find(key));
  }
  /// Occupied-voxel cells (8 x 8 columns) as (cx, cy) pairs, for dirty-region bookkeeping.
  static uint32_t cellOf(int kx, int ky) { return cellKey(kx >> kCellBits, ky >> kCellBits); }
  /// Calls f for the voxels of cell (cx, cy) with kz in [kz_lo, kz_hi].
  template <typename F>
  void forEachInCell(int cx, int cy, int kz_lo, int kz_hi, F&& f) const;
  bool contains(const octomap::OcTreeKey& key) const { return find(key) != nullptr; }

  /// Calls f(const IndexedVoxel&) for each voxel whose column centre lies within r_vox voxel
  /// edges of column (kx, ky) and whose kz is in [kz_lo, kz_hi].
  template <typename F>
  void forEachInDisc(int kx, int ky, double r_vox, int kz_lo, int kz_hi, F&& f) const;

  /// Calls f for the voxels of one column with kz in [kz_lo, kz_hi], bottom up.
  template <typename F>
  void forEachInColumn(int kx, int ky, int kz_lo, int kz_hi, F&& f) const;

  /// Calls f for every voxel, in canonical order.
  template <typename F>
  void forEach(F&& f) const;

 private:
  static uint32_t cellKey(int cx, int cy) {
    return (static_cast<uint32_t>(cx) << 16) | static_cast<uint32_t>(cy);
  }
  static bool less(const IndexedVoxel& a, const IndexedVoxel& b) {
    if (a.kz != b.kz) return a.kz < b.kz;
    if (a.ky != b.ky) return a.ky < b.ky;
    return a.kx < b.kx;
  }
  const std::vector<IndexedVoxel>* cell(int cx, int cy) const {
    auto it = cells_.find(cellKey(cx, cy));
    return it == cells_.end() ? nullptr : &it->second;
  }

  std::unordered_map<uint32_t, std::vector<IndexedVoxel>> cells_;
  std::size_t size_ = 0;
};

template <typename F>
void VoxelIndex::forEachInDisc(int kx, int ky, double r_vox, int kz_lo, int kz_hi, F&& f) const {
  if (kz_hi < kz_lo) return;
  const int r = static_cast<int>(r_vox);
  // Squared distances between columns are integers: d2 <= r_vox^2 iff d2 <= floor(r_vox^2).
  const int r2i = static_cast<int>(std::floor(r_vox * r_vox + 1e-9));
  const int x0 = std::max(0, kx - r), x1 = std::min(65535, kx + r);
  const int y0 = std::max(0, ky - r), y1 = std::min(65535, ky + r);
  IndexedVoxel probe;
  probe.kz = static_cast<uint16_t>(std::clamp(kz_lo, 0, 65535));
  probe.ky = 0;
  probe.kx = 0;
  for (int cy = y0 >> kCellBits; cy <= (y1 >> kCellBits); ++cy) {
    for (int cx = x0 >> kCellBits; cx <= (x1 >> kCellBits); ++cx) {
      const std::vector<IndexedVoxel>* c = cell(cx, cy);
      if (!c) continue;
      auto it = std::lower_bound(c->begin(), c->end(), probe, less);
      const auto end = c->end();
      while (it != end && it->kz <= kz_hi) {
        // Rows of this level past the disc: jump to the next level (entries are sorted by
        // kz, ky, kx). Integer distances: exact, and no conversions in the scan.
        if (it->ky > y1) {
          IndexedVoxel next;
          next.kz = static_cast<uint16_t>(it->kz + 1);
          if (next.kz == 0) break;
          it = std::lower_bound(it, end, next, less);
          continue;
        }
        const int dx = static_cast<int>(it->kx) - kx, dy = static_cast<int>(it->ky) - ky;
        if (dy >= -r && dx * dx + dy * dy <= r2i) f(*it);
        ++it;
      }
    }
  }
}

template <typename F>
void VoxelIndex::forEachInColumn(int kx, int ky, int kz_lo, int kz_hi, F&& f) const {
  if (kz_hi < kz_lo) return;
  const std::vector<IndexedVoxel>* c = cell(kx >> kCellBits, ky >> kCellBits);
  if (!c) return;
  IndexedVoxel probe;
  probe.kz = static_cast<uint16_t>(std::clamp(kz_lo, 0, 65535));
  auto it = std::lower_bound(c->begin(), c->end(), probe, less);
  for (; it != c->end() && it->kz <= kz_hi; ++it) {
    if (it->kx == kx && it->ky == ky) f(*it);
  }
}

template <typename F>
void VoxelIndex::forEachInCell(int cx, int cy, int kz_lo, int kz_hi, F&& f) const {
  if (kz_hi < kz_lo) return;
  const std::vector<IndexedVoxel>* c = cell(cx, cy);
  if (!c) return;
  IndexedVoxel probe;
  probe.kz = static_cast<uint16_t>(std::clamp(kz_lo, 0, 65535));
  auto it = std::lower_bound(c->begin(), c->end(), probe, less);
  for (; it != c->end() && it->kz <= kz_hi; ++it) f(*it);
}

template <typename F>
void VoxelIndex::forEach(F&& f) const {
  std::vector<uint32_t> keys;
  keys.reserve(cells_.size());
  for (const auto& kv : cells_) keys.push_back(kv.first);
  std::sort(keys.begin(), keys.end(), [](uint32_t a, uint32_t b) {
    const uint32_t ay = a & 0xFFFF, by = b & 0xFFFF;
    return ay != by ? ay < by : (a >> 16) < (b >> 16);
  });
  for (uint32_t k : keys) {
    for (const IndexedVoxel& v : cells_.at(k)) f(v);
  }
}

}  // namespace octotrav
