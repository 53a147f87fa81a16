#pragma once

#include <Eigen/Core>

#include "scenarios/Aabb.h"

namespace octotrav::scenarios {

/// A closed convex solid of a scene (every scene part is built from these). Convexity makes a
/// vertical line meet a solid in at most one interval, which the ground truth relies on.
class Solid {
 public:
  virtual ~Solid() = default;
  virtual Aabb bounds() const = 0;
  /// Nearest entry of the ray o + t d (d unit) for t in (0, t_max]; false when none. A ray
  /// starting inside the solid does not hit it (a sensor is never inside a wall).
  virtual bool intersectRay(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max,
                            double& t_hit) const = 0;
  /// The interval [z_lo, z_hi] where the vertical line through (x, y) is inside the solid.
  virtual bool columnInterval(double x, double y, double& z_lo, double& z_hi) const = 0;
};

}  // namespace octotrav::scenarios
