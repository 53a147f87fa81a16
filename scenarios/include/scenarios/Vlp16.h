#pragma once

#include <octomap/Pointcloud.h>

#include <Eigen/Geometry>
#include <functional>
#include <random>
#include <vector>

#include "scenarios/SolidBvh.h"
#include "scenarios/Vlp16Config.h"

namespace octotrav::scenarios {

/// One revolution of the sensor, as the driver would hand it over.
struct Vlp16Scan {
  octomap::Pointcloud points_sensor;  ///< returns in the sensor frame at the scan's stamp
  Eigen::Isometry3d T_W_S = Eigen::Isometry3d::Identity();  ///< sensor pose at the stamp
  double stamp_s = 0.0;
  std::size_t rays = 0;     ///< rays fired
  std::size_t returns = 0;  ///< rays that hit a surface within range
};

/// Casts the VLP-16's rays against a scene. Missing returns (nothing hit within range) are left
/// out, as the real sensor does. With skew, each firing uses the sensor pose at its own time
/// while the points are still given in the frame at the scan's stamp, so motion during the
/// revolution distorts the scan as it does on the robot.
class Vlp16 {
 public:
  /// Sensor pose in the map frame at a time [s].
  using PoseAt = std::function<Eigen::Isometry3d(double time_s)>;
  /// Told of every ray fired: origin, unit direction (map frame) and the exact distance to the
  /// surface it meets, negative when none within range (the ground truth's observations).
  using RaySink =
      std::function<void(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_hit)>;

  explicit Vlp16(const Vlp16Config& config);

  /// One revolution starting at stamp_s; each ray is also handed to `sink` when there is one.
  Vlp16Scan scan(const SolidBvh& scene, const PoseAt& pose_at, double stamp_s,
                 const RaySink* sink = nullptr);

  const Vlp16Config& config() const { return config_; }
  /// Unit ray directions in the sensor frame, firing order (azimuth-major).
  const std::vector<Eigen::Vector3d>& directions() const { return directions_; }

 private:
  Vlp16Config config_;
  std::vector<Eigen::Vector3d> directions_;
  std::mt19937 rng_;
  std::normal_distribution<double> noise_;
};

}  // namespace octotrav::scenarios
