#include "server/ros2/SurfaceMarkers.h"

#include <algorithm>
#include <cmath>

#include "octree_trav/TravOcTreeNode.h"

namespace octotrav::ros2 {

Rgba costColor(float t, TravState state) {
  if (state == TravState::kUnknown || !std::isfinite(t)) return {0.5f, 0.5f, 0.5f, 1.f};
  const float c = std::clamp(t, 0.f, 1.f);
  // Through yellow rather than a dark brown halfway: full red up to 0.5 on the way up, full
  // green down from 0.5.
  return {std::min(1.f, 2.f * c), std::min(1.f, 2.f * (1.f - c)), 0.f, 1.f};
}

SurfaceMarkers buildSurfaceMarkers(const std::vector<VoxelAnswer>& voxels, double res,
                                   std::size_t max_voxels) {
  SurfaceMarkers m;
  m.surface.scale = {res, res, res};
  m.touched.scale = {res, res, 0.25 * res};
  const Rgba blue{0.1f, 0.4f, 1.f, 1.f};
  for (const VoxelAnswer& v : voxels) {
    if (!v.found) continue;
    ++m.total;
    if (m.surface.points.size() >= max_voxels) continue;
    m.surface.points.push_back({v.x, v.y, v.z});
    m.surface.colors.push_back(costColor(v.t, v.state));
    if (v.flags & kFlagTouched) {
      // A plate lying on the voxel's top face, so that both the cost and the touch show.
      m.touched.points.push_back({v.x, v.y, v.z + 0.5 * res + 0.125 * res});
      m.touched.colors.push_back(blue);
    }
  }
  return m;
}

}  // namespace octotrav::ros2
