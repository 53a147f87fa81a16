#pragma once

// OcTreeKey.h is not self-contained: it needs these first.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "octree_trav/TraversabilityState.h"

namespace octotrav {

/// The answer for one place on the ground: the surface voxel that answered, or none.
struct VoxelAnswer {
  bool found = false;               ///< a surface voxel answered
  octomap::OcTreeKey key{0, 0, 0};  ///< its key (valid when found)
  double x = 0, y = 0, z = 0;       ///< its centre [m, map frame]; the query point when !found
  TravState state = TravState::kUnknown;
  float t = std::numeric_limits<float>::quiet_NaN();       ///< score, NaN when !found
  float sigma2 = std::numeric_limits<float>::quiet_NaN();  ///< variance, NaN when !found
  uint8_t flags = 0;  ///< VoxelFlag bits (kFlagTouched is the public one)
  uint8_t touch_count = 0;
};

}  // namespace octotrav
