#include "scenarios/TactileScores.h"

#include <cmath>
#include <limits>

namespace octotrav::scenarios {

double TactileScores::onGroundShare() const {
  if (touched_voxels == 0) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(on_ground) / static_cast<double>(touched_voxels);
}

namespace {
// Whether a top surface of the solids lies within one voxel edge of height z in the column at
// (x, y) or, with ring 1, in one of the 8 columns around it.
bool groundNear(const SolidBvh& scene, double x, double y, double z, double res, int ring) {
  for (int dy = -ring; dy <= ring; ++dy) {
    for (int dx = -ring; dx <= ring; ++dx) {
      for (const Eigen::Vector2d& iv : scene.columnIntervals(x + dx * res, y + dy * res)) {
        if (std::abs(iv.y() - z) <= res + 1e-9) return true;
      }
    }
  }
  return false;
}
}  // namespace

void scoreTouchedVoxels(const TraversabilityMap& map, const SolidBvh& scene, TactileScores& s) {
  s.touched_voxels = 0;
  s.on_ground = 0;
  s.on_ground_column = 0;
  const double res = map.resolution();
  map.index().forEach([&](const IndexedVoxel& v) {
    if (!(v.flags & kFlagTouched)) return;
    ++s.touched_voxels;
    const octomap::point3d c = map.tree().keyToCoord(v.key());
    if (groundNear(scene, c.x(), c.y(), c.z(), res, 0)) ++s.on_ground_column;
    if (groundNear(scene, c.x(), c.y(), c.z(), res, 1)) ++s.on_ground;
  });
}

}  // namespace octotrav::scenarios
