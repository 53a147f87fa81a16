#pragma once

// OcTreeKey.h is not self-contained: it needs these first.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "octree_trav/TraversabilityEstimator.h"
#include "octree_trav/VoxelAnswer.h"
#include "octree_trav/VoxelIndex.h"

namespace octotrav {

/// The prediction for a column with no surface voxel near the query height
/// (TraversabilityEstimator::infer, docs/traversability.md "Queries"), computed without the
/// repeated gathers of a growing disc: the footprint is read first; if it does not surround the
/// column, the disc of the largest support radius is read once and each larger radius filters it
/// by distance (the index's canonical order is kept, so every sum is the same). When even the
/// whole disc cannot surround the column, the answer is known at once: nothing.
///
/// For a batch of queries on one map (unchanged while it lives), the index cells read are copied
/// once per height window into a cache that the following queries share, so a query costs no
/// hash look-ups of the index. Not thread-safe: one per thread.
class ColumnInference {
 public:
  /// @param res the estimator's resolution; `cache` keeps the cells read for later queries
  ColumnInference(const TraversabilityEstimator& estimator, const VoxelIndex& index, double res,
                  bool cache);

  /// Same contract and result as TraversabilityEstimator::infer.
  VoxelAnswer infer(const octomap::OcTreeKey& column_key, double z_hint, double resolution);

 private:
  /// One voxel of a cell as the prediction reads it.
  struct Entry {
    uint16_t kx, ky;
    float z;
    uint16_t t_q;    // quantised score (kNoScore: none)
    uint16_t n_eff;  // min(n, n_sat), n_sat for a filled voxel
    bool surface;
  };
  /// A supporting candidate, with its squared column distance and its sector.
  struct Candidate {
    double dx, dy, z, d, w, t;
    int kx, ky;
    int sector;
  };
  struct Obstacle {
    double d2, z;
    int kx, ky;
  };

  /// Calls f(entry) for the voxels of the index within r_vox of (kx, ky) and with kz in
  /// [kz_lo, kz_hi], in the index's canonical order (that of VoxelIndex::forEachInDisc).
  template <typename F>
  void forEachInDisc(int kx, int ky, double r_vox, int kz_lo, int kz_hi, F&& f);
  const std::vector<Entry>& cachedCell(int cx, int cy, int kz_lo, int kz_hi);
  Entry entryOf(const IndexedVoxel& u) const;
  /// Gathers the candidates and obstacles of the disc r [m].
  void gather(const octomap::OcTreeKey& ck, double r, int kz_lo, int kz_hi, double z_hint);
  /// The support within the disc r [m] among the gathered candidates: those in the band of the
  /// one nearest to z_hint; true when it surrounds the column.
  bool support(const octomap::OcTreeKey& ck, double r, double z_hint);

  const TraversabilityEstimator& est_;
  const VoxelIndex& index_;
  double res_;
  bool use_cache_;
  std::unordered_map<uint64_t, std::vector<Entry>> cells_;  // (cell, kz window) -> voxels
  std::vector<Candidate> cand_;
  std::vector<Obstacle> obstacles_;
  std::vector<const Candidate*> sup_;
  std::vector<double> kernel_;
  std::array<bool, 8> covered_{};
};

/// One prediction with no cache: TraversabilityEstimator::infer's implementation.
VoxelAnswer inferColumn(const TraversabilityEstimator& estimator, const VoxelIndex& index,
                        double res, const octomap::OcTreeKey& column_key, double z_hint,
                        double resolution);

}  // namespace octotrav
