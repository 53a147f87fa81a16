#include "octree_trav/insertion/ScanPoints.h"

#include <cmath>

#include "octree_trav/TravOcTree.h"

namespace octotrav {

bool admitPoint(const ScanPoints& scan, std::size_t i, const TravOcTree& tree, ScanInsertStats& st,
                octomap::point3d& world, octomap::OcTreeKey& key) {
  const octomap::point3d& p = scan.points[i];
  if (scan.rotation) {
    // In the sensor frame: a point at the sensor itself is a beam with no return.
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) {
      ++st.dropped_nonfinite;
      return false;
    }
    if (p.x() == 0.f && p.y() == 0.f && p.z() == 0.f) {
      ++st.dropped_no_return;
      return false;
    }
    const double(*R)[3] = scan.rotation;
    const double px = p.x(), py = p.y(), pz = p.z();
    const octomap::point3d& t = scan.origin;
    world =
        octomap::point3d(static_cast<float>(R[0][0] * px + R[0][1] * py + R[0][2] * pz + t.x()),
                         static_cast<float>(R[1][0] * px + R[1][1] * py + R[1][2] * pz + t.y()),
                         static_cast<float>(R[2][0] * px + R[2][1] * py + R[2][2] * pz + t.z()));
  } else {
    world = p;
  }
  if (!std::isfinite(world.x()) || !std::isfinite(world.y()) || !std::isfinite(world.z())) {
    ++st.dropped_nonfinite;
    return false;
  }
  if (world == scan.origin) {
    ++st.dropped_no_return;
    return false;
  }
  if (!tree.coordToKeyChecked(world, key)) {
    ++st.refused_out_of_range;
    return false;
  }
  return true;
}

}  // namespace octotrav
