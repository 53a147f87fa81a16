#pragma once

#include <string>

#include "octree_trav/Status.h"
#include "octree_trav/TraversabilityMap.h"

namespace octotrav::cli {

/// Writes the occupied voxels as an OctoMap ColorOcTree (.ot) that stock OctoMap programs
/// (octovis, convert_octree) read without our tree type: occupancy log-odds as in the map,
/// colours as voxelColour() (surface green to red by t). Free space is left out. Atomic.
/// Returns the number of voxels written.
Result<std::size_t> writeColorOcTree(const TraversabilityMap& map, const std::string& path);

}  // namespace octotrav::cli
