#pragma once

// OcTreeKey.h is not self-contained: it needs these first.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>

#include <cstdint>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace octotrav {

/// The predictions (TraversabilityEstimator::infer) already made on a map, by column and query
/// height, so that the same points asked again (a planner that plans every cycle over the same
/// lattice) are answered without the disc reads. A prediction reads only index voxels within
/// `reach` columns of its own and within the levels of its height
/// (ColumnInference::readLevels); the map tells the memo every voxel whose index entry changed
/// (forgetAround), and the memo forgets every prediction that may read it, so an answer it
/// gives is the one a new prediction would give. Predictions far from what a scan changes, or
/// at other heights (the ground's, under changes on a deck or a wall's top), stay.
///
/// Kept in blocks of 16 x 16 columns: forgetting is per block (a few look-ups per changed
/// block), not per prediction. A block keeps the levels its predictions read, and a change
/// forgets it only at one of them and within reach of one of its columns (a disc, not the
/// square of blocks around it). Bounded: past kMaxEntries it starts again empty.
/// Thread-safe (const queries of one map may run at once).
class PredictionMemo {
 public:
  static constexpr int kBlockBits = 4;
  static constexpr std::size_t kMaxEntries = std::size_t{1} << 17;

  struct Query {
    uint16_t kx = 0, ky = 0;
    double z = 0;  ///< the query height, as given
  };
  /// A prediction: nothing (found false), or the predicted voxel's kz, score and variance.
  struct Prediction {
    bool found = false;
    uint16_t kz = 0;
    float t = 0.f, sigma2 = 0.f;
  };
  struct Stats {
    std::size_t entries = 0;
    std::size_t hits = 0, misses = 0;
    std::size_t forgotten = 0;  ///< entries dropped because a change could reach them
  };

  /// @param reach_vox how far a prediction reads [voxel edges]; @param resolution the map's
  /// [m]; @param clearance_m the robot's clearance height (the levels a prediction reads)
  PredictionMemo(double reach_vox, double resolution, double clearance_m);

  /// For each query, whether the memo holds its prediction (hit[i]) and, if so, out[i].
  void findAll(const std::vector<Query>& queries, std::vector<Prediction>& out,
               std::vector<uint8_t>& hit) const;
  bool find(const Query& q, Prediction& out) const;
  /// Keeps predictions made on the map as it is now.
  void insertAll(const std::vector<Query>& queries, const std::vector<Prediction>& predictions);
  void insert(const Query& q, const Prediction& p);

  /// Forgets every prediction that may read one of these voxels (changed voxels' keys; a
  /// change also changes the surface bit of the voxel below it, so that level counts too).
  void forgetAround(const octomap::OcTreeKey* first, const octomap::OcTreeKey* last);
  void forgetAround(const std::vector<octomap::OcTreeKey>& changed) {
    forgetAround(changed.data(), changed.data() + changed.size());
  }
  void clear();

  Stats stats() const;

 private:
  struct InBlock {
    uint8_t column;  // (ky & 15) * 16 + (kx & 15)
    uint64_t z_bits;
    bool operator==(const InBlock& o) const { return column == o.column && z_bits == o.z_bits; }
  };
  struct InBlockHash {
    std::size_t operator()(const InBlock& k) const {
      return static_cast<std::size_t>((k.z_bits ^ (uint64_t{k.column} << 56)) *
                                      0x9E3779B97F4A7C15ull);
    }
  };
  struct Block {
    std::unordered_map<InBlock, Prediction, InBlockHash> entries;
    int kz_lo = 1 << 20, kz_hi = -(1 << 20);  // the levels its predictions read, all of them
  };
  /// The changes within one block, as forgetting tests them against another block.
  struct Source {
    int x0, x1, y0, y1;       // the changed columns' bounds
    std::vector<int> levels;  // the changed voxels' kz, sorted, unique
  };
  bool reaches(const Source& s, uint32_t block, const Block& b) const;
  static uint32_t blockOf(int kx, int ky) {
    return (static_cast<uint32_t>(kx >> kBlockBits) << 16) |
           static_cast<uint32_t>(ky >> kBlockBits);
  }
  static InBlock inBlock(const Query& q);
  bool findLocked(const Query& q, Prediction& out) const;
  void insertLocked(const Query& q, const Prediction& p);

  int reach_blocks_;  // blocks on each side of a changed one that a prediction may read it from
  int reach_d2_;      // the largest squared column distance a prediction reads at [edges^2]
  double resolution_, clearance_m_;
  mutable std::mutex mutex_;
  std::unordered_map<uint32_t, Block> blocks_;
  std::size_t entries_ = 0;
  mutable std::size_t hits_ = 0, misses_ = 0;
  std::size_t forgotten_ = 0;
};

}  // namespace octotrav
