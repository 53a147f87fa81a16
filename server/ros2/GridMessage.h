#pragma once

#include <cstdint>
#include <vector>

#include "octree_trav/Grid2D.h"

namespace octotrav::ros2 {

/// nav_msgs/OccupancyGrid's content without DDS: MapMetaData and the cells.
struct OccupancyGridOut {
  float resolution = 0;                             ///< [m]
  uint32_t width = 0, height = 0;                   ///< cells along x, along y
  double origin_x = 0, origin_y = 0, origin_z = 0;  ///< corner of cell (0, 0) [m]
  const std::vector<int8_t>* data = nullptr;        ///< width * height, row-major from origin
};

/// The map's 2D projection of one floor as an OccupancyGrid: the values are the projection's
/// (round(100 t) for traversable and non-traversable cells, -1 for unknown), the origin is the
/// corner of cell (0, 0) at the floor's height, axes those of the map frame.
OccupancyGridOut toOccupancyGrid(const Grid2D& grid);

}  // namespace octotrav::ros2
