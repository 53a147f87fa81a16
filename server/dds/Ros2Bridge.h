#pragma once

#include <dds/dds.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "server/ros2/Ros2Options.h"
#include "server/service/MapService.h"

namespace octotrav::dds {

/// ROS 2's standard messages in and out of the server (docs/ros2.md): PointCloud2 on the
/// cloud topic, the sensor pose from rt/tf, rt/tf_static and an optional PoseStamped topic;
/// an OccupancyGrid per floor and a MarkerArray of surface voxels. Inputs are taken by the
/// server's input thread (pollInputs), outputs published by its output thread (publishDue);
/// the two share nothing but the MapService, which is thread-safe.
class Ros2Bridge {
 public:
  /// Creates the readers and writers in the participant. @throws DdsError
  Ros2Bridge(dds_entity_t participant, server::MapService& service, std::string map_frame,
             ros2::Ros2Options options);
  ~Ros2Bridge();
  Ros2Bridge(const Ros2Bridge&) = delete;
  Ros2Bridge& operator=(const Ros2Bridge&) = delete;

  /// Read conditions of the input readers, for the input thread's waitset.
  std::vector<dds_entity_t> conditions() const;
  /// Takes transforms, poses and clouds; inserts every cloud whose transform is known (its
  /// change goes to the service's listener, as every change does), refuses
  /// (and counts) clouds that cannot be read or whose transform did not come within the wait.
  /// @return true when something was taken or refused (the status is worth publishing)
  bool pollInputs();
  /// Clouds are waiting for their transform (the input thread should come back soon).
  bool waiting() const;
  /// Publishes the grids and the markers that are due and whose map revision is new.
  void publishDue();
  /// How often publishDue() has something to do at most [s].
  double period_s() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace octotrav::dds
