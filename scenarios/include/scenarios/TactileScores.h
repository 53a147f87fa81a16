#pragma once

#include <cstddef>

#include "octree_trav/TraversabilityMap.h"
#include "scenarios/SolidBvh.h"

namespace octotrav::scenarios {

/// What the simulated pads did to the map, and whether the touches are where the ground is.
struct TactileScores {
  bool enabled = false;
  std::size_t frames = 0;          ///< robot frames simulated and sent through the fuser
  std::size_t contacts = 0;        ///< contact points above the fuser's pressure threshold
  std::size_t filled = 0;          ///< surface voxels the touches created where the LiDAR saw none
  std::size_t touched_voxels = 0;  ///< voxels of the final map marked touched
  /// Of those, with the true ground within one voxel: a top surface of the solids within one
  /// voxel edge of the voxel's centre height, in its column or one of the 8 around it.
  std::size_t on_ground = 0;
  /// Of those, with such a top surface in the voxel's own column (stricter: a touch that went
  /// to a neighbour's edge, e.g. at the foot of a step, is off in its own column).
  std::size_t on_ground_column = 0;
  double seconds = 0.0;  ///< simulation and fusion

  /// Share of touched voxels on the true ground (NaN when none was touched).
  double onGroundShare() const;
};

/// Counts the touched voxels of the map and checks each against the scene's exact ground (the
/// tops of the solids' union per column), both ways of TactileScores.
void scoreTouchedVoxels(const TraversabilityMap& map, const SolidBvh& scene, TactileScores& s);

}  // namespace octotrav::scenarios
