#pragma once

// OcTreeKey.h is not self-contained: it needs these first.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>

#include <array>
#include <memory>

#include "octree_trav/insertion/ClampedFreeMask.h"
#include "octree_trav/insertion/ScanPoints.h"

namespace octotrav {

class TravOcTree;
class TravOcTreeNode;
class VoxelIndex;
struct FastInsertScratch;

/// A write to the tree that was not a scan's insertion: to one leaf (a touch, a filled-in
/// contact, a payload cleared), or anywhere (a load, a clear, OctoMap's own updateNode).
struct TreeWrite {
  static TreeWrite leaf(const octomap::OcTreeKey& key) { return TreeWrite{true, key}; }
  static TreeWrite anywhere() { return TreeWrite{false, octomap::OcTreeKey()}; }
  bool one_leaf;
  octomap::OcTreeKey key;  ///< the leaf, when one_leaf
};

/// The fast insertion of scans (InsertionMode::kFast): endpoints by voxel, free space cast by
/// FreeSpaceCaster on a few threads, one sorted batch of key updates into the tree. It owns
/// what it keeps from scan to scan: its buffers (a scan allocates nothing once they have grown
/// to its size) and the ClampedFreeMask, whose marks are promises about the tree: whoever
/// writes the tree by another path tells it through onExternalWrite.
class ScanInserter {
 public:
  explicit ScanInserter(double resolution);
  ~ScanInserter();
  ScanInserter(ScanInserter&&) noexcept;
  ScanInserter& operator=(ScanInserter&&) noexcept;

  /// Inserts the scan's rays (endpoints within max_range [m] are hits; rays past it free space
  /// only) into the tree, reading the index's measured surfaces for the pass-over rule, on up
  /// to `threads` threads (the result does not depend on the count). Counts the points and
  /// voxels in `st`; `changed` gets the occupied voxels created, removed or re-measured.
  void insert(const ScanPoints& scan, double max_range, unsigned threads, TravOcTree& tree,
              const VoxelIndex& index, ScanInsertStats& st,
              std::vector<octomap::OcTreeKey>& changed);
  /// The last insertion's changed leaves, as its batch left them (the order of `changed`).
  const std::vector<TravOcTreeNode>& changedLeaves() const;
  /// The leaves the last insertion's misses created (Morton codes): space first seen free.
  const std::vector<uint64_t>& createdFree() const;

  /// The one hook for every other write to the tree: forgets the marks the write may have
  /// broken (a leaf's eight siblings, whose parent may now merge or split; anywhere: all).
  void onExternalWrite(const TreeWrite& write);

 private:
  /// The scan's admitted points as hits and far ends (Morton order, then point order);
  /// returns the key box of the origin and all of them.
  std::array<octomap::OcTreeKey, 2> collectEndpoints(const ScanPoints& scan, double max_range,
                                                     unsigned threads, const TravOcTree& tree,
                                                     ScanInsertStats& st);
  /// One key update per hit voxel and one ray per hit or far-end voxel; returns the rays'
  /// total length.
  double planRays(const octomap::point3d& origin);
  /// Casts the planned rays on up to `threads` casters; the first holds the merged result.
  void castRays(const octomap::point3d& origin, const std::array<octomap::OcTreeKey, 2>& box,
                double cost, unsigned threads, const VoxelIndex& index);
  /// The hits and the cast misses as one batch into the tree; the mask keeps its promise.
  void applyBatch(const octomap::point3d& origin, unsigned threads, TravOcTree& tree,
                  ScanInsertStats& st, std::vector<octomap::OcTreeKey>& changed);

  std::unique_ptr<FastInsertScratch> scratch_;
  /// The leaves that misses left at the clamping minimum, kept from scan to scan: a later
  /// scan's misses there are left out of its batch.
  ClampedFreeMask clamped_free_;
};

}  // namespace octotrav
