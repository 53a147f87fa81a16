#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "server/ros2/Floors.h"

namespace octotrav::ros2 {

/// What the server does for ROS 2 robots (docs/design.md section 5 and docs/ros2.md).
struct Ros2Options {
  std::string cloud_topic;  ///< --cloud-topic: PointCloud2 input (ROS name); empty: none
  std::string pose_topic;   ///< --pose-topic: PoseStamped of pose_frame; empty: none
  std::string pose_frame = "base_link";    ///< --pose-frame: the frame whose pose pose_topic gives
  std::vector<Floor> floors;               ///< --floors: one OccupancyGrid topic each
  double tf_wait_s = 0.5;                  ///< --tf-wait: how long a cloud waits for its transform
  double grid_rate_hz = 1.0;               ///< --grid-rate: most grids a second (0: none)
  double marker_rate_hz = 1.0;             ///< --marker-rate: most marker arrays a second (0: none)
  std::size_t marker_max_voxels = 250000;  ///< surface voxels in one marker array at most
  std::size_t max_cloud_points = 4000000;  ///< larger clouds are refused
  std::size_t max_waiting_clouds = 16;     ///< clouds waiting for a transform at most
};

}  // namespace octotrav::ros2
