#pragma once

// OcTreeKey.h is not self-contained: it needs these first.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>
#include <octomap/Pointcloud.h>

#include "octree_trav/ScanInsertStats.h"

namespace octotrav {

class TravOcTree;

/// A scan's points as given, in the sensor frame (with the pose's rotation and origin) or, with
/// no rotation, in the map frame.
struct ScanPoints {
  const octomap::Pointcloud& points;
  const double (*rotation)[3];  ///< 3 x 3, row major; null: the points are in the map frame
  octomap::point3d origin;      ///< the sensor origin in the map frame
};

/// Whether point i of the scan is inserted, counting in `st` why not; its map-frame point and
/// key when it is. The one rule of both insertions (fast and exact).
bool admitPoint(const ScanPoints& scan, std::size_t i, const TravOcTree& tree, ScanInsertStats& st,
                octomap::point3d& world, octomap::OcTreeKey& key);

}  // namespace octotrav
