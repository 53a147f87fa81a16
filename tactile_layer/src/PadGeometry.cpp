#include "tactile_layer/PadGeometry.h"

namespace octotrav::tactile {

Eigen::Vector3d PadGeometry::contactPoint(int r, int c) const {
  return {(r + 0.5) * pitchX() - 0.5 * size_x_m, (c + 0.5) * pitchY() - 0.5 * size_y_m, 0.0};
}

}  // namespace octotrav::tactile
