#pragma once

#include <octomap/octomap_types.h>

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "octree_trav/FreeSpaceCaster.h"
#include "octree_trav/KeyUpdate.h"
#include "octree_trav/TravOcTreeNode.h"

namespace octotrav {

/// What ScanInserter keeps from scan to scan besides its mask: one FreeSpaceCaster per casting
/// thread and the per-scan buffers, so that a scan allocates nothing once they have grown to its
/// size.
struct FastInsertScratch {
  explicit FastInsertScratch(double res) : resolution(res) {}

  /// Makes sure there are at least n casters (before threads use them).
  void reserveCasters(std::size_t n) {
    while (casters.size() < n) casters.push_back(std::make_unique<FreeSpaceCaster>(resolution));
  }

  double resolution;
  std::vector<std::unique_ptr<FreeSpaceCaster>> casters;
  /// Per point given: the map-frame point (a ray cut at max range: its end), by the point's
  /// index; the points dropped leave their slots unread.
  std::vector<octomap::point3d> world;
  std::vector<std::pair<uint64_t, uint32_t>> hits;      // (Morton code, point index)
  std::vector<std::pair<uint64_t, uint32_t>> far_ends;  // (Morton code, point index)
  /// The hits and far ends the other threads found in their shares of the points.
  std::vector<std::vector<std::pair<uint64_t, uint32_t>>> share_hits, share_far_ends;
  std::vector<std::pair<uint64_t, uint32_t>> sort_tmp;
  std::vector<octomap::point3d> ray_ends;  // the rays cast, one per voxel
  std::vector<double> ray_cost;            // running sum of their lengths
  std::vector<KeyUpdate> hit_updates;
  std::vector<KeyUpdate> batch;  // written over each scan: only collectInto's count is this scan's
  std::vector<float> heights;
  std::vector<TravOcTreeNode> changed_leaves;  // the batch's changed leaves, as it left them
  std::vector<uint64_t> clamped;               // this batch's leaves left at the minimum
  std::vector<uint64_t> created_free;          // this batch's leaves a miss created
};

}  // namespace octotrav
