#pragma once

#include <Eigen/Geometry>

#include "scenarios/RobotPath.h"
#include "scenarios/SolidBvh.h"

namespace octotrav::scenarios {

/// Puts the robot on the scene's ground along its path: the footprint frame (base_footprint)
/// stands on the top surface nearest to the path's height hint, pitched and rolled by the
/// ground under the tracks; the sensor rides on it at its mount pose (from the URDF).
class RobotPoser {
 public:
  RobotPoser(const SolidBvh& scene, const RobotPath& path, const Eigen::Isometry3d& T_F_S);

  /// Ground height under (x, y) nearest to z_hint [m]; z_hint when there is no ground; the
  /// highest ground of the column when z_hint is NaN.
  double groundHeight(double x, double y, double z_hint) const;
  /// Footprint frame in the map frame at a time.
  Eigen::Isometry3d footprintPose(double time_s) const;
  /// Sensor in the map frame at a time.
  Eigen::Isometry3d sensorPose(double time_s) const { return footprintPose(time_s) * T_F_S_; }

 private:
  const SolidBvh& scene_;
  const RobotPath& path_;
  Eigen::Isometry3d T_F_S_;
};

}  // namespace octotrav::scenarios
