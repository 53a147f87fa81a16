#pragma once

#include <string>

#include "octree_trav/Status.h"
#include "octree_trav/TraversabilityMap.h"

namespace octotrav::cli {

/// Writes the surface voxels' centres as a binary PLY point cloud (x y z float, red green blue
/// uchar), coloured as voxelColour() does, atomically. Returns the number of points written.
Result<std::size_t> writeSurfacePly(const TraversabilityMap& map, const std::string& path);

}  // namespace octotrav::cli
