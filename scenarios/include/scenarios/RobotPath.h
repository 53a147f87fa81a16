#pragma once

#include <vector>

namespace octotrav::scenarios {

/// A way point of the robot's path: a place on the ground and the speed from it to the next.
struct Waypoint {
  double x = 0, y = 0;  ///< [m, map frame]
  /// Ground height hint [m]: picks the level where floors overlap; NaN: the highest ground.
  double z = 0;
  double speed_mps = 0.5;
};

/// Where the robot is at a time along its path.
struct PathSample {
  double x = 0, y = 0, z_hint = 0;
  double yaw_rad = 0;  ///< heading of the current segment
};

/// The robot's path: straight segments between way points driven at each way point's speed.
class RobotPath {
 public:
  RobotPath() = default;
  /// Needs at least two way points and positive speeds (SceneLoader checks both).
  explicit RobotPath(std::vector<Waypoint> waypoints);

  double duration() const { return times_.empty() ? 0.0 : times_.back(); }
  double length() const;
  PathSample at(double time_s) const;
  /// Horizontal distance from (x, y) to the nearest point of the path [m].
  double distanceTo(double x, double y) const;
  /// Same, only over the part of the path driven until time_s.
  double distanceTo(double x, double y, double until_s) const;
  const std::vector<Waypoint>& waypoints() const { return waypoints_; }

 private:
  std::vector<Waypoint> waypoints_;
  std::vector<double> times_;  // arrival time at each way point
};

}  // namespace octotrav::scenarios
