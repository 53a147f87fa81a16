#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <limits>

namespace octotrav::scenarios {

/// An axis-aligned bounding box [m, map frame].
struct Aabb {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());

  void extend(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void extend(const Aabb& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  bool empty() const { return (lo.array() > hi.array()).any(); }
  Eigen::Vector3d centre() const { return 0.5 * (lo + hi); }
  bool containsXY(double x, double y) const {
    return x >= lo.x() && x <= hi.x() && y >= lo.y() && y <= hi.y();
  }

  /// Slab test: true when the ray o + t d meets the box for some t in [0, t_max], with t_entry
  /// the first such t; inv_d holds 1/d per axis (infinite where d is 0).
  bool rayEntry(const Eigen::Vector3d& o, const Eigen::Vector3d& inv_d, double t_max,
                double& t_entry) const {
    double t0 = 0.0, t1 = t_max;
    for (int a = 0; a < 3; ++a) {
      double ta = (lo[a] - o[a]) * inv_d[a];
      double tb = (hi[a] - o[a]) * inv_d[a];
      if (ta > tb) std::swap(ta, tb);
      // NaN (0 * inf) means the origin lies on a slab plane of a parallel ray: keep going.
      if (ta == ta) t0 = std::max(t0, ta);
      if (tb == tb) t1 = std::min(t1, tb);
      if (t0 > t1) return false;
    }
    t_entry = t0;
    return true;
  }
  bool hitByRay(const Eigen::Vector3d& o, const Eigen::Vector3d& inv_d, double t_max) const {
    double t;
    return rayEntry(o, inv_d, t_max, t);
  }
};

}  // namespace octotrav::scenarios
