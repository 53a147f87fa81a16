#pragma once

#include <octomap/octomap_types.h>

// OcTreeKey.h is not self-contained: it needs these first.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "octree_trav/KeyUpdate.h"
#include "octree_trav/MortonKey.h"

namespace octotrav {

class ClampedFreeMask;

/// A voxel holding a measured surface, and the surface's height [m].
struct SurfaceVoxel {
  octomap::OcTreeKey key;
  float z;
};

/// Appends to `out` every voxel with a measured surface among the keys [lo, hi] (inclusive, per
/// axis), in any order.
using SurfaceSource = std::function<void(const octomap::OcTreeKey& lo, const octomap::OcTreeKey& hi,
                                         std::vector<SurfaceVoxel>& out)>;

/// Casts the free-space part of a scan's rays into a voxel bitmap of the scan's bounding box,
/// so that each voxel crossed by any number of rays costs one bit test per crossing and is
/// handed to the tree once. Blocks of B^3 voxels (B a power of two, aligned in key space) are
/// allocated as rays reach them; bits inside a block are in Morton order, so the freed voxels
/// come out already sorted for a batched tree update.
///
/// The pass-over rule (PassOverRule.h) holds per crossing: a voxel holding a measured surface
/// is freed only by a ray that crosses it below that surface. The surfaces of a block are fetched
/// once, when a ray first reaches it (one look-up per block, not per voxel), and kept as a bit per
/// voxel plus the heights in bit order.
///
/// Freeing is an OR over crossings, so the rays of a scan may be split between casters (one per
/// thread, nothing shared) begun on the same box and merged afterwards: the result is the same.
class FreeSpaceCaster {
 public:
  /// @param key_to_coord_offset OctoMap's tree_max_val (32768 for 16-level trees)
  FreeSpaceCaster(double resolution, int key_to_coord_offset = 32768);

  /// Starts a scan whose rays stay within the keys [lo, hi] (inclusive, per axis). `surfaces`
  /// (may be empty: no surface anywhere) is called only during cast(), from the casting thread.
  void begin(const octomap::OcTreeKey& lo, const octomap::OcTreeKey& hi,
             SurfaceSource surfaces = {});

  /// Casts the ray from `origin` to `end` (end voxel excluded, as OctoMap's computeRayKeys);
  /// the end's key must lie in the box.
  void cast(const octomap::point3d& origin, const octomap::point3d& end);

  /// ORs the voxels `other` freed into this one's; both were begun on the same box.
  void mergeFrom(const FreeSpaceCaster& other);

  /// Unfrees the voxels `known` marks (a miss would leave their leaves as they are); returns
  /// how many. Does nothing when the box's blocks are not the mask's (a box so large that its
  /// blocks grew past 8^3).
  std::size_t dropMarked(const ClampedFreeMask& known);

  /// Appends every freed voxel as a miss, in Morton order.
  void collect(std::vector<KeyUpdate>& out) const;
  /// Writes the union of `hits` (sorted by Morton code) and the freed voxels as misses, in
  /// Morton order, into `out` from its start; a freed voxel that is also hit is left out
  /// (occupied wins). Returns how many it wrote. `out` is grown when too small, never shrunk:
  /// past the count it holds what an earlier call left (a batch reused scan after scan is not
  /// cleared and refilled with default values each time). The batch a scan applies, without a
  /// list of the misses on their own; on up to `threads` threads, each writing a run of blocks.
  std::size_t collectInto(const std::vector<KeyUpdate>& hits, std::vector<KeyUpdate>& out,
                          unsigned threads = 1) const;

  std::size_t crossings() const { return crossings_; }

 private:
  /// The blocks in Morton order: (block code, block number).
  std::vector<std::pair<uint64_t, std::size_t>> blockOrder() const;
  /// Calls f(const KeyUpdate&) for every freed voxel of the blocks order[b0, b1), as a miss, in
  /// Morton order.
  template <typename F>
  void forEachFreed(const std::vector<std::pair<uint64_t, std::size_t>>& order, std::size_t b0,
                    std::size_t b1, F&& f) const;
  struct Block {
    uint32_t bx, by, bz;
    std::size_t offset;    // of its words in words_: candidate bits, then freed bits
    std::size_t surfaces;  // its first surface height in surface_z_ (in bit order)
  };
  std::size_t freedIn(const Block& b) const;
  /// Whether a ray freed the voxel at key.
  bool isFreed(const octomap::OcTreeKey& key) const;

  // A block's bitmaps and surfaces, as a ray in it reads them.
  struct BlockView {
    uint64_t* cand;
    uint64_t* freed;
    const uint32_t* rank;
    const float* zs;
  };

  // The block at this entry of the box table (keys >> shift_: bx, by, bz), allocated on first use.
  BlockView blockAt(std::size_t table_index, uint32_t bx, uint32_t by, uint32_t bz);
  // Returns the block's number + 1 (0: outside the box), allocating it on first use, with its
  // surfaces when `fill`.
  uint32_t blockSlot(uint32_t bx, uint32_t by, uint32_t bz, bool fill);
  double coord(int key) const { return (double(key - offset_) + 0.5) * res_; }
  int keyOf(double c) const { return static_cast<int>(std::floor(c / res_)) + offset_; }

  double res_;
  int offset_;
  unsigned shift_ = 3;  // block edge B = 1 << shift_
  std::size_t words_per_bitset_ = 8;
  uint32_t lo_[3] = {0, 0, 0};
  uint32_t dims_[3] = {0, 0, 0};
  std::vector<uint32_t> spread_;  // in-block coordinate -> its bits of the Morton index
  std::vector<uint32_t> table_;   // block number + 1 per block of the box, 0: none
  std::vector<Block> blocks_;
  std::vector<uint64_t> words_;
  std::vector<uint32_t> rank_;    // per block and word: candidate bits in the words before
  std::vector<float> surface_z_;  // per block, the candidates' surface heights in bit order
  std::vector<SurfaceVoxel> scratch_;
  std::vector<std::pair<uint32_t, float>> scratch_bits_;
  SurfaceSource surfaces_;
  std::size_t crossings_ = 0;
};

}  // namespace octotrav
