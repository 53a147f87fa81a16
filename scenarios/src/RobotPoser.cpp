#include "scenarios/RobotPoser.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace octotrav::scenarios {

namespace {
// Half the track length and half the track gauge of the body the pose is levelled on [m].
constexpr double kHalfLength = 0.30;
constexpr double kHalfGauge = 0.20;
// A top farther above the hint than this is an overhang, not ground the robot reaches.
constexpr double kReachAbove = 0.45;
}  // namespace

RobotPoser::RobotPoser(const SolidBvh& scene, const RobotPath& path, const Eigen::Isometry3d& T_F_S)
    : scene_(scene), path_(path), T_F_S_(T_F_S) {}

double RobotPoser::groundHeight(double x, double y, double z_hint) const {
  const auto intervals = scene_.columnIntervals(x, y);
  // Without a hint the robot is on the column's highest ground (open terrain).
  if (std::isnan(z_hint)) return intervals.empty() ? 0.0 : intervals.back().y();
  double best = z_hint, best_d = std::numeric_limits<double>::infinity();
  for (const auto& iv : intervals) {
    const double top = iv.y();
    if (top > z_hint + kReachAbove) continue;
    const double d = std::abs(top - z_hint);
    if (d < best_d) {
      best_d = d;
      best = top;
    }
  }
  return best;
}

Eigen::Isometry3d RobotPoser::footprintPose(double time_s) const {
  const PathSample s = path_.at(time_s);
  const double c = std::cos(s.yaw_rad), sn = std::sin(s.yaw_rad);
  const double z = groundHeight(s.x, s.y, s.z_hint);
  // Levelled on the highest ground under each end and side: tracks rest on what sticks up.
  const double zf = groundHeight(s.x + kHalfLength * c, s.y + kHalfLength * sn, z);
  const double zb = groundHeight(s.x - kHalfLength * c, s.y - kHalfLength * sn, z);
  const double zl = groundHeight(s.x - kHalfGauge * sn, s.y + kHalfGauge * c, z);
  const double zr = groundHeight(s.x + kHalfGauge * sn, s.y - kHalfGauge * c, z);
  const double pitch = -std::atan2(zf - zb, 2 * kHalfLength);  // nose up is negative about y
  const double roll = std::atan2(zl - zr, 2 * kHalfGauge);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(s.x, s.y, std::max({z, 0.5 * (zf + zb), 0.5 * (zl + zr)}));
  T.linear() = (Eigen::AngleAxisd(s.yaw_rad, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

}  // namespace octotrav::scenarios
