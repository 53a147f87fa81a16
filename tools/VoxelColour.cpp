#include "VoxelColour.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace octotrav::cli {

float scoreOf(const IndexedVoxel& v) {
  return static_cast<float>(TravOcTreeNode::dequantiseScore(v.t_q));
}

Rgb voxelColour(const TraversabilityMap& map, const IndexedVoxel& v) {
  if (!v.surface()) return Rgb{90, 90, 90};
  const float t = scoreOf(v);
  if (!std::isfinite(t) || map.state(t, v.sigma2) == TravState::kUnknown) return Rgb{170, 170, 170};
  const float f = std::clamp(t, 0.f, 1.f);
  return Rgb{static_cast<uint8_t>(std::lround(255 * f)),
             static_cast<uint8_t>(std::lround(255 * (1 - f))), 0};
}

}  // namespace octotrav::cli
