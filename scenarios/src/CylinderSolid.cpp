#include "scenarios/CylinderSolid.h"

#include <cmath>

namespace octotrav::scenarios {

CylinderSolid::CylinderSolid(double cx, double cy, double radius, double z_lo, double z_hi)
    : cx_(cx), cy_(cy), r_(radius), z_lo_(z_lo), z_hi_(z_hi) {}

Aabb CylinderSolid::bounds() const {
  Aabb b;
  b.extend(Eigen::Vector3d(cx_ - r_, cy_ - r_, z_lo_));
  b.extend(Eigen::Vector3d(cx_ + r_, cy_ + r_, z_hi_));
  return b;
}

bool CylinderSolid::intersectRay(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max,
                                 double& t_hit) const {
  // Entry is the later of the side's entry and the caps' slab entry.
  double t_in = 0.0, t_out = t_max;
  const double ox = o.x() - cx_, oy = o.y() - cy_;
  const double a = d.x() * d.x() + d.y() * d.y();
  const double c = ox * ox + oy * oy - r_ * r_;
  bool side_entry = false;
  if (a < 1e-15) {
    if (c > 0) return false;
  } else {
    const double b = ox * d.x() + oy * d.y();
    const double disc = b * b - a * c;
    if (disc < 0) return false;
    const double s = std::sqrt(disc);
    const double t0 = (-b - s) / a, t1 = (-b + s) / a;
    if (t0 > t_in) {
      t_in = t0;
      side_entry = true;
    }
    t_out = std::min(t_out, t1);
  }
  bool cap_entry = false;
  if (std::abs(d.z()) < 1e-15) {
    if (o.z() < z_lo_ || o.z() > z_hi_) return false;
  } else {
    double ta = (z_lo_ - o.z()) / d.z(), tb = (z_hi_ - o.z()) / d.z();
    if (ta > tb) std::swap(ta, tb);
    if (ta > t_in) {
      t_in = ta;
      cap_entry = true;
    }
    t_out = std::min(t_out, tb);
  }
  if (t_in > t_out || !(side_entry || cap_entry) || !(t_in > 0.0)) return false;
  t_hit = t_in;
  return true;
}

bool CylinderSolid::columnInterval(double x, double y, double& z_lo, double& z_hi) const {
  const double dx = x - cx_, dy = y - cy_;
  if (dx * dx + dy * dy > r_ * r_) return false;
  z_lo = z_lo_;
  z_hi = z_hi_;
  return true;
}

}  // namespace octotrav::scenarios
