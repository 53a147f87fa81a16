#pragma once

#include <string>
#include <vector>

#include "Ros2Std.h"
#include "server/ros2/GridMessage.h"
#include "server/ros2/PointCloudDecoder.h"
#include "server/ros2/Rigid.h"
#include "server/ros2/SurfaceMarkers.h"

namespace octotrav::dds {

/// ROS 2 standard samples <-> the pure types of server/ros2. Outgoing samples borrow the
/// memory of the holder they are filled from: keep it alive until the sample is written.

/// A view of a PointCloud2 sample (its data stays the sample's).
ros2::PointCloudIn toPointCloudIn(const sensor_msgs_msg_dds__PointCloud2_& c);

ros2::Rigid toRigid(const geometry_msgs_msg_dds__Transform_& t);
ros2::Rigid toRigid(const geometry_msgs_msg_dds__Pose_& p);

/// An OccupancyGrid sample and the storage it points into.
struct GridSample {
  nav_msgs_msg_dds__OccupancyGrid_ msg{};
  std::string frame;
};
void fillGrid(const ros2::OccupancyGridOut& g, const std::string& frame,
              const builtin_interfaces_msg_dds__Time_& stamp, GridSample& out);

/// A MarkerArray sample and the storage it points into.
struct MarkerArraySample {
  visualization_msgs_msg_dds__MarkerArray_ msg{};
  std::string frame;
  std::vector<visualization_msgs_msg_dds__Marker_> markers;
  std::vector<std::string> ns;
  std::vector<std::vector<geometry_msgs_msg_dds__Point_>> points;
  std::vector<std::vector<std_msgs_msg_dds__ColorRGBA_>> colors;
};
void fillMarkers(const ros2::SurfaceMarkers& m, const std::string& frame,
                 const builtin_interfaces_msg_dds__Time_& stamp, MarkerArraySample& out);

}  // namespace octotrav::dds
