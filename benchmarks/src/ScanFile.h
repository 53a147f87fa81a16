#pragma once

#include <octomap/Pointcloud.h>
#include <octomap/math/Pose6D.h>

#include <string>
#include <vector>

#include "octree_trav/Status.h"

namespace octotrav::bench {

/// One recorded scan: points in the sensor frame and the sensor pose in the map frame.
struct RecordedScan {
  double stamp_s = 0;
  octomap::pose6d T_W_S;
  octomap::Pointcloud points_sensor;
};

/// A compact binary file of recorded scans, so that every engine of a comparison reads exactly
/// the same input and none pays for simulating it. Layout (little-endian): "OTSCANS1", uint64
/// scan count, then per scan: float64 stamp, float64 x y z qw qx qy qz, uint32 n, n x float32
/// x y z.
Status writeScanFile(const std::string& path, const std::vector<RecordedScan>& scans);
Result<std::vector<RecordedScan>> readScanFile(const std::string& path);

}  // namespace octotrav::bench
