#pragma once

#include <cstdint>

#include "octree_trav/TraversabilityMap.h"

namespace octotrav::cli {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
};

/// Colour of an occupied voxel for the PLY and ColorOcTree exports: surface voxels with a known
/// state run from green (t = 0) to red (t = 1); uncertain surface voxels are light grey, voxels
/// that are not surface (walls, the inside of things) dark grey.
Rgb voxelColour(const TraversabilityMap& map, const IndexedVoxel& v);

/// Score of an index voxel, NaN when it has none.
float scoreOf(const IndexedVoxel& v);

}  // namespace octotrav::cli
