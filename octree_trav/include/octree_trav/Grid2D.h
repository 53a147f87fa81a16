#pragma once

#include <cstdint>
#include <vector>

namespace octotrav {

/// A 2D projection raster laid out as nav_msgs/OccupancyGrid: row-major from the cell at
/// `origin`, x along a row; values round(100 t) for traversable and non-traversable cells, -1 for
/// unknown. `state` keeps the TravState of each cell for pictures.
struct Grid2D {
  double origin_x = 0, origin_y = 0;  ///< lower-left corner of cell (0, 0) [m, map frame]
  double height = 0;                  ///< height of interest [m]
  double resolution = 0;              ///< cell edge [m]
  uint32_t width = 0, rows = 0;       ///< cells along x, cells along y
  std::vector<int8_t> data;           ///< width * rows values
  std::vector<int8_t> state;          ///< TravState per cell
  std::vector<float> t;               ///< score per cell, NaN where no surface voxel answered
};

}  // namespace octotrav
