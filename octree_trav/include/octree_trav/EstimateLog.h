#pragma once

// OcTreeKey.h is not self-contained: it needs these first.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>

#include "octree_trav/TraversabilityEstimator.h"

namespace octotrav {

/// The estimates one change of a map computed, kept so that an identical copy of the map (the
/// server's second copy of its left-right pair) applying the same change can take them instead
/// of computing them again: the estimator is deterministic, so the copy's dirty voxels and their
/// estimates are the same. Each traversability update of the change is one batch; a copy
/// replaying the log checks that its own batch lists the same voxels in the same order, and
/// computes its estimates itself when it does not (counted in mismatches()).
class EstimateLog {
 public:
  void clear() {
    batches_.clear();
    cursor_ = 0;
  }
  /// Batches recorded.
  std::size_t batches() const { return batches_.size(); }
  /// Batches a replay took from the log / computed itself because its voxels differed.
  std::size_t replayed() const { return replayed_; }
  std::size_t mismatches() const { return mismatches_; }

 private:
  friend class TraversabilityMap;
  struct Batch {
    std::vector<octomap::OcTreeKey> keys;
    std::vector<VoxelEstimate> results;
    /// The footprints the update left (TraversabilityMap::setFoldChanges), by packed key, and
    /// whether it emptied its table first: the copy keeps the same ones, so that it can fold the
    /// next change in when its turn to compute comes.
    std::vector<std::pair<uint64_t, FootprintState>> footprints;
    bool footprints_emptied = false;
  };
  std::vector<Batch> batches_;
  std::size_t cursor_ = 0;  // next batch a replay takes
  std::size_t replayed_ = 0;
  std::size_t mismatches_ = 0;
};

}  // namespace octotrav
