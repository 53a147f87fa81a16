#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "octree_trav/ColumnFace.h"
#include "octree_trav/VoxelIndex.h"

namespace octotrav {

/// One index voxel that changed since the last update: as the update before left it and as it
/// is now (absent: not occupied then, or not now).
struct VoxelChange {
  IndexedVoxel before, after;
  bool had_before = false, has_after = false;
  /// The faces of its column now: ChangedVoxels::faces()[faces_begin, faces_end).
  uint32_t faces_begin = 0, faces_end = 0;

  const IndexedVoxel& either() const { return has_after ? after : before; }
};

/// The voxels changed since the last update, found by column: what an estimate folds into the
/// footprint it kept. Changes lie in cells of 8 x 8 columns over their bounding box (a dense
/// table of the cells, a few hundred kilobytes for a scan's), each cell's changes together.
class ChangedVoxels {
 public:
  /// Replaces the changes (each key once; in key order, a column's changes stay together).
  void assign(std::vector<VoxelChange> changes);
  void clear();
  std::size_t size() const { return changes_.size(); }

  /// Finds the faces of each changed column once: faces_of(kx, ky, out) appends the column's
  /// (ColumnFace) to out; each change then names its column's.
  template <typename F>
  void findColumnFaces(F&& faces_of) {
    faces_.clear();
    // Within a cell the changes come column by column (assign() keeps the key order).
    for (std::size_t i = 0; i < changes_.size();) {
      const IndexedVoxel& k = changes_[i].either();
      const uint32_t first = static_cast<uint32_t>(faces_.size());
      faces_of(static_cast<int>(k.kx), static_cast<int>(k.ky), faces_);
      const uint32_t last = static_cast<uint32_t>(faces_.size());
      for (; i < changes_.size(); ++i) {
        const IndexedVoxel& c = changes_[i].either();
        if (c.kx != k.kx || c.ky != k.ky) break;
        changes_[i].faces_begin = first;
        changes_[i].faces_end = last;
      }
    }
    has_faces_ = true;
  }
  /// Whether findColumnFaces() ran since the last assign().
  bool hasColumnFaces() const { return has_faces_; }
  const ColumnFace* facesBegin(const VoxelChange& c) const { return faces_.data() + c.faces_begin; }
  const ColumnFace* facesEnd(const VoxelChange& c) const { return faces_.data() + c.faces_end; }

  /// A change's key, kept apart from the change: a voxel's fold reads the keys of every change
  /// in the cells around it and only the few in its reach read the change itself.
  struct Key {
    uint16_t kx, ky, kz;
  };

  /// Calls f(const VoxelChange&) for each change whose column lies within the square
  /// |kx' - kx| <= r, |ky' - ky| <= r, and for some columns around it (those of the same cells).
  template <typename F>
  void forEachNear(int kx, int ky, int r, F&& f) const {
    forEachKeyNear(kx, ky, r, [&f](const Key&, const VoxelChange& c) { f(c); });
  }
  /// The same, calling f(const Key&, const VoxelChange&).
  template <typename F>
  void forEachKeyNear(int kx, int ky, int r, F&& f) const {
    if (changes_.empty()) return;
    const int b = VoxelIndex::kCellBits;
    const int cx0 = std::max((kx - r) >> b, cx0_), cx1 = std::min((kx + r) >> b, cx0_ + w_ - 1);
    const int cy0 = std::max((ky - r) >> b, cy0_), cy1 = std::min((ky + r) >> b, cy0_ + h_ - 1);
    for (int cy = cy0; cy <= cy1; ++cy) {
      const uint32_t* row = begin_.data() + static_cast<std::size_t>(cy - cy0_) * w_;
      for (int cx = cx0; cx <= cx1; ++cx) {
        const std::size_t c = static_cast<std::size_t>(cx - cx0_);
        for (uint32_t i = row[c], e = row[c + 1]; i < e; ++i) f(keys_[i], changes_[i]);
      }
    }
  }

 private:
  std::vector<VoxelChange> changes_;  ///< by cell, row major over the box
  std::vector<Key> keys_;             ///< changes_[i]'s key
  /// changes of cell (cx, cy) are [begin_[k], begin_[k + 1]), k = (cy - cy0_) w_ + (cx - cx0_)
  std::vector<uint32_t> begin_;
  std::vector<ColumnFace> faces_;
  bool has_faces_ = false;
  int cx0_ = 0, cy0_ = 0, w_ = 0, h_ = 0;
};

}  // namespace octotrav
