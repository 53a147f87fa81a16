#pragma once

#include <cstddef>

namespace octotrav {

/// What one scan did to the map.
struct ScanInsertStats {
  std::size_t points_in = 0;             ///< points given
  std::size_t points_used = 0;           ///< points cast as rays
  std::size_t dropped_nonfinite = 0;     ///< NaN or infinite coordinates
  std::size_t dropped_no_return = 0;     ///< exactly at the sensor origin (no return)
  std::size_t refused_out_of_range = 0;  ///< outside the octree's addressable range
  std::size_t beyond_max_range = 0;      ///< farther than max_range: free ray only, no endpoint
  std::size_t voxels_changed = 0;        ///< occupied voxels created, removed or re-measured
  std::size_t voxels_unchanged = 0;      ///< of those, re-measured but the same to the estimator
  std::size_t voxels_recomputed = 0;     ///< voxels whose traversability was recomputed
  /// Fast insertion: voxels the rays freed (hits excluded), and of those the ones left out of
  /// the tree's update because an earlier scan's misses had clamped their leaves free already.
  std::size_t voxels_freed = 0;
  std::size_t misses_left_out = 0;
  /// Of those, surface voxels whose support stayed at the footprint radius, and those whose
  /// support grew past it (each reads up to the largest support disc); the rest are not
  /// surface voxels (a look at the voxel above).
  std::size_t recomputed_footprint = 0;
  std::size_t recomputed_grown = 0;
  bool traversability_updated = false;  ///< the update ran after this scan (setRefreshEvery)
  double seconds_insert = 0.0;          ///< ray casting and tree update
  double seconds_traversability = 0.0;  ///< the incremental traversability update
};

}  // namespace octotrav
