#pragma once

#include <Eigen/Geometry>

namespace octotrav::ros2 {

/// A rigid transform T_a_b: maps points of frame b into frame a (p_a = q * p_b + t).
struct Rigid {
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();

  Rigid operator*(const Rigid& o) const { return {t + q * o.t, (q * o.q).normalized()}; }
  Rigid inverse() const {
    const Eigen::Quaterniond qi = q.conjugate();
    return {-(qi * t), qi};
  }
  /// Between a (s = 0) and b (s = 1): translation interpolated linearly, rotation by slerp.
  static Rigid interpolate(const Rigid& a, const Rigid& b, double s) {
    return {a.t + s * (b.t - a.t), a.q.slerp(s, b.q).normalized()};
  }
};

}  // namespace octotrav::ros2
