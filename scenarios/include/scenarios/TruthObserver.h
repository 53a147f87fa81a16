#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "scenarios/GroundTruth.h"
#include "scenarios/SolidBvh.h"

namespace octotrav::scenarios {

/// Marks which truth cells the simulated sensor observed, from its rays themselves, never from
/// the map: a cell's ground is seen when a ray ends on its top face within the map's range; the
/// drop of a drop-only cell is seen when a ray crosses, in free space, one of the footprint's
/// columns without ground, within the step limit of the cell's height (where its ground would
/// have to be). docs/scenarios.md, "Observed".
class TruthObserver {
 public:
  /// @param max_range_m the map's insertion range: farther endpoints never reach the map, and a
  ///        ray's free space is taken up to it
  TruthObserver(GroundTruth& truth, const SolidBvh& solids, double max_range_m);

  /// One ray from o along the unit direction d; t_hit the distance to the first surface it
  /// meets, negative when it meets none (no return: the sensor drops it, nothing is seen).
  void ray(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_hit);
  /// Writes the drops seen into the truth (the grounds seen are written as the rays come).
  void finish();

 private:
  void groundHit(const Eigen::Vector3d& p);
  void freeSegment(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double length);

  struct Watch {
    float z = 0;               // the height of the drop-only cells it is for
    float z_lo = 0, z_hi = 0;  // where their ground would have to be
    uint8_t seen = 0;
  };

  GroundTruth& truth_;
  const SolidBvh& solids_;
  double max_range_;
  double res_;
  std::vector<uint32_t> watch_begin_;  // per column into watches_; one past the end last
  // Blocks of kBlock x kBlock columns that hold a watched column: the walk along a ray skips
  // the others whole (most of the floor is far from any drop).
  static constexpr int kBlock = 8;
  std::vector<uint8_t> block_watched_;
  int blocks_x_ = 0, blocks_y_ = 0;
  std::vector<Watch> watches_;
  Eigen::Vector3d watch_lo_, watch_hi_;  // bounds of every watched column's bands
  bool any_watch_ = false;
};

}  // namespace octotrav::scenarios
