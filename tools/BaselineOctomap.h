#pragma once

#include <octomap/Pointcloud.h>
#include <octomap/octomap_types.h>

#include <cstddef>
#include <vector>

#include "octree_trav/RobotParams.h"

namespace octotrav::cli {

/// Keeps the scans a build inserted and times plain octomap::OcTree::insertPointCloud on the same
/// points (after the same drops of non-finite and no-return points), the same poses, resolution,
/// sensor model and maximum range, in the same process: the baseline the project reports.
class BaselineOctomap {
 public:
  void addScan(const octomap::Pointcloud& points_sensor, const octomap::pose6d& T_W_S);

  struct Timing {
    std::size_t scans = 0;
    std::size_t points = 0;
    double seconds = 0.0;
    std::size_t leaf_nodes = 0;
  };
  Timing run(const RobotParams& params) const;

 private:
  std::vector<octomap::Pointcloud> clouds_;
  std::vector<octomap::pose6d> poses_;
};

}  // namespace octotrav::cli
