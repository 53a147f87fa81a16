#include "server/ros2/GridMessage.h"

namespace octotrav::ros2 {

OccupancyGridOut toOccupancyGrid(const Grid2D& g) {
  OccupancyGridOut o;
  o.resolution = static_cast<float>(g.resolution);
  o.width = g.width;
  o.height = g.rows;
  o.origin_x = g.origin_x;
  o.origin_y = g.origin_y;
  o.origin_z = g.height;
  o.data = &g.data;
  return o;
}

}  // namespace octotrav::ros2
