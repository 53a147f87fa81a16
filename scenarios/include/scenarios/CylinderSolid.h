#pragma once

#include "scenarios/Solid.h"

namespace octotrav::scenarios {

/// An upright cylinder (a pillar, a barrel, a pipe stood on end).
class CylinderSolid : public Solid {
 public:
  CylinderSolid(double cx, double cy, double radius, double z_lo, double z_hi);

  Aabb bounds() const override;
  bool intersectRay(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max,
                    double& t_hit) const override;
  bool columnInterval(double x, double y, double& z_lo, double& z_hi) const override;

 private:
  double cx_, cy_, r_, z_lo_, z_hi_;
};

}  // namespace octotrav::scenarios
