#pragma once

#include <string>

#include "octree_trav/Grid2D.h"
#include "octree_trav/Status.h"
#include "octree_trav/TraversabilityState.h"
#include "octree_trav/image/RgbaImage.h"

namespace octotrav::image {

struct GridPictureOptions {
  int cell_pixels = 0;       ///< pixels per cell edge; 0 picks one (1..8) for ~800 px maps
  double t_threshold = 0.5;  ///< t_th, the top of the traversable colour ramp
  std::string title;         ///< drawn above the map; empty: "2D projection at z = ... m"
};

/// Where the map lies in the picture. North (+y) is up: row 0 of the grid is at the bottom.
struct GridPictureLayout {
  int map_x = 0, map_y = 0;  ///< top-left pixel of the map area
  int cell_pixels = 1;
  uint32_t cells_x = 0, cells_y = 0;
  uint32_t image_width = 0, image_height = 0;
  /// Top-left pixel of cell (ix, iy) of the grid.
  int cellLeft(uint32_t ix) const { return map_x + static_cast<int>(ix) * cell_pixels; }
  int cellTop(uint32_t iy) const {
    return map_y + static_cast<int>(cells_y - 1 - iy) * cell_pixels;
  }
};

/// Colour of a cell: green shaded by t for traversable (brighter is lower cost), red for
/// non-traversable, grey for unknown.
Rgba cellColour(TravState state, float t, double t_threshold);

GridPictureLayout layoutGridPicture(const Grid2D& grid, const GridPictureOptions& options);

/// The 2D projection as a picture: the map, a title, a north arrow, a scale bar and a legend
/// with the colour scale of t.
/// @retval kInvalidArgument when the grid has no cells, its arrays do not match its size, or the
///         picture would exceed 2^28 pixels
Result<RgbaImage> renderGridPicture(const Grid2D& grid, const GridPictureOptions& options);

/// renderGridPicture, then writePng (atomic).
Status writeGridPng(const Grid2D& grid, const std::string& path, const GridPictureOptions& options);

}  // namespace octotrav::image
