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
/// columns without ground lower than the step limit below the cell (where ground the robot
/// could step onto would have stopped it). docs/scenarios.md, "Observed".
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

  GroundTruth& truth_;
  const SolidBvh& solids_;
  double max_range_;
  double res_;
  // Per column: watched (a drop column of a drop-only cell), and the lowest height a ray
  // crossed it at in free space (+inf before any).
  std::vector<uint8_t> watched_;
  std::vector<float> lowest_free_;
  // Blocks of kBlock x kBlock columns that hold a watched column: the walk along a ray skips
  // the others whole (most of the floor is far from any drop).
  static constexpr int kBlock = 8;
  std::vector<uint8_t> block_watched_;
  int blocks_x_ = 0, blocks_y_ = 0;
  Eigen::Vector3d watch_lo_, watch_hi_;  // bounds of the watched columns, up to the highest band
  bool any_watch_ = false;
};

}  // namespace octotrav::scenarios
