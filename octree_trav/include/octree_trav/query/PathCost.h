#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "octree_trav/Status.h"

namespace octotrav {

class TraversabilityMap;

/// What following a polyline over the ground costs the robot, from the surface voxels under
/// its samples (docs/dds.md, path_cost).
struct PathCost {
  double cost = 0;       ///< sum of t * step length [m]; unknown samples count as t = 1
  double max_t = 0;      ///< NaN when no sample was known
  bool blocked = false;  ///< some sample is not traversable (unknown counts)
  std::array<double, 3> first_blocked{};  ///< NaN when not blocked
  double touched_share = 0;               ///< share of samples on touched voxels
  double length = 0;                      ///< polyline length [m]
  uint32_t samples = 0;
};

/// The most samples one polyline may take: a bound on the work of one call.
constexpr std::size_t kMaxPathSamples = 2000000;

/// The cost of the polyline (map frame [m]), sampled at the map's resolution: each segment in
/// ceil(length / resolution) equal steps, the first vertex once, each sample answered as
/// query() answers it. Refuses an empty polyline, a vertex that is not finite or is outside
/// the octree's range, and a polyline longer than kMaxPathSamples steps.
Result<PathCost> pathCost(const TraversabilityMap& map,
                          const std::vector<std::array<double, 3>>& polyline);

}  // namespace octotrav
