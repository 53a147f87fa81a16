#pragma once

// OcTreeKey.h is not self-contained: it needs these first.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>

#include <array>
#include <cstdint>
#include <memory>
#include <utility>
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
/// With the cache (a batch of queries on one map, unchanged while it lives), the index cells a
/// query reads are sorted once per query height into the voxels that can support a prediction at
/// that height and the others, with the bounds of the former; the queries that follow share them
/// and need no look-up in the index, and a column the supporting voxels of the cells around it
/// cannot surround is answered from the bounds alone (first for the whole index cell the column
/// lies in, which queries off the map share). Not thread-safe: one per thread.
class ColumnInference {
 public:
  /// @param res the estimator's resolution; `cache` keeps the cells read for later queries
  ColumnInference(const TraversabilityEstimator& estimator, const VoxelIndex& index, double res,
                  bool cache);

  /// Same contract and result as TraversabilityEstimator::infer.
  VoxelAnswer infer(const octomap::OcTreeKey& column_key, double z_hint, double resolution);

  /// The levels [first, second] a prediction at z_hint reads: every read of the index it makes
  /// is of voxels within them, so a change at any other level leaves it as it is.
  static std::pair<int, int> readLevels(double z_hint, double resolution, double clearance_m);

 private:
  /// A voxel that can support a prediction at the query height, with its sector once gathered.
  struct Candidate {
    uint16_t kx, ky;
    float z;
    uint16_t t_q;    // quantised score
    uint16_t n_eff;  // min(n, n_sat), n_sat for a filled voxel
    int8_t sector;
    uint8_t level;  // with the cache, in the largest disc: the first of grow()'s discs holding it
  };
  /// Any voxel in the height window: an obstacle when it lies in the footprint.
  struct Obstacle {
    uint16_t kx, ky;
    float z;
  };
  /// One index cell as the queries at one height read it, in the index's order.
  struct Slice {
    std::vector<Candidate> cand;
    std::vector<Obstacle> other;           // every voxel of the window (candidates too)
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // bounds of the candidates' columns
  };

  /// Sorts voxel u into candidate and obstacle for a query at z_hint.
  template <typename Out>
  void classify(const IndexedVoxel& u, double z_hint, Out&& out) const;
  /// The sector of a candidate at offset (ix, iy), and the kernel at radius r [m] by offset:
  /// tabulated with the cache (the same values, computed once per batch).
  int sectorAt(int ix, int iy) const;
  const double* kernelTable(double r);  // by (|iy|, |ix|); null without the cache
  const Slice& slice(int cx, int cy, int kz_lo, int kz_hi, double z_hint);
  /// Gathers the candidates and obstacles of the disc r [m], in the index's order.
  void gather(const octomap::OcTreeKey& ck, double r, int kz_lo, int kz_hi, double z_hint);
  /// From the cached cells' bounds alone: false when, for no column of [qx0, qx1] x [qy0, qy1],
  /// the candidates within the largest disc can surround it (too few, or two sectors empty
  /// whatever their exact places).
  bool mightSurround(int qx0, int qx1, int qy0, int qy1, double r_max, int kz_lo, int kz_hi,
                     double z_hint);
  /// The support within the disc r [m] among the gathered candidates: those in the band of the
  /// one nearest to z_hint; true when it surrounds the column.
  bool support(const octomap::OcTreeKey& ck, double r, double z_hint);
  /// support() at each radius the growth visits after r, up to r_max, over the candidates of the
  /// largest disc: true, with r set to the first that surrounds the column and sup_ its support.
  bool grow(const octomap::OcTreeKey& ck, double& r, double r_max, double z_hint);

  const TraversabilityEstimator& est_;
  const VoxelIndex& index_;
  double res_;
  bool use_cache_;
  // (cell, kz window) -> slice, for cache_z_: open addressing (a prediction reads about 80 cells,
  // twice; a node-based map's look-ups were a quarter of a batch's time).
  std::vector<uint64_t> slot_keys_;  // kEmptySlot where free; size a power of two
  std::vector<uint32_t> slot_of_;    // index into slices_
  std::vector<Slice> slices_;
  uint64_t cache_z_ = 0;  // bits of the query height the cache holds
  // mightSurround() for every column of the last query's cell, at its height and kz window.
  bool block_known_ = false, block_might_ = false;
  uint64_t block_cell_ = 0, block_z_ = 0, block_kz_ = 0;
  /// Leaves the elements that resize() adds uninitialised: the gather writes each before use.
  template <typename T>
  struct NoInitAllocator : std::allocator<T> {
    template <typename U>
    struct rebind {
      using other = NoInitAllocator<U>;
    };
    NoInitAllocator() = default;
    template <typename U>
    NoInitAllocator(const NoInitAllocator<U>&) noexcept {}
    template <typename U>
    void construct(U* p) noexcept {
      ::new (static_cast<void*>(p)) U;
    }
    template <typename U, typename... Args>
    void construct(U* p, Args&&... args) {
      ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
  };
  std::vector<Candidate, NoInitAllocator<Candidate>> cand_;
  std::vector<Obstacle> obstacles_;
  std::vector<const Candidate*> sup_;
  std::vector<double> kernel_, scores_;  // per support of the prediction
  std::vector<double> count_weights_;    // min(n, n_sat) / n_sat by n
  int table_r_;                          // half-width of the tables [voxel edges]
  double r_first_;                       // the growth's first radius: the footprint [m]
  std::vector<int8_t> sectors_;          // by offset (filled with the cache)
  // By squared offset: the first of grow()'s discs that holds it (filled with the cache). The
  // growth always starts at the footprint, so its discs are the same for every prediction.
  std::vector<uint8_t> level_by_d2_;
  std::vector<double> kernel_radii_;          // the radii kernels_ holds, in order of first use
  std::vector<std::vector<double>> kernels_;  // by (|iy|, |ix|)
  std::array<bool, 8> covered_{};
};

/// One prediction with no cache: TraversabilityEstimator::infer's implementation.
VoxelAnswer inferColumn(const TraversabilityEstimator& estimator, const VoxelIndex& index,
                        double res, const octomap::OcTreeKey& column_key, double z_hint,
                        double resolution);

}  // namespace octotrav
