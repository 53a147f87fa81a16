#include "scenarios/ConvexSolid.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

namespace octotrav::scenarios {

ConvexSolid::ConvexSolid(std::vector<Eigen::Vector3d> vertices,
                         const std::vector<std::array<int, 3>>& faces) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& v : vertices) {
    centroid += v;
    bounds_.extend(v);
  }
  centroid /= static_cast<double>(vertices.size());
  for (const auto& f : faces) {
    const Eigen::Vector3d& a = vertices[f[0]];
    Eigen::Vector3d n = (vertices[f[1]] - a).cross(vertices[f[2]] - a);
    const double len = n.norm();
    if (!(len > 1e-12)) continue;  // a degenerate face adds no constraint
    n /= len;
    double d = n.dot(a);
    if (n.dot(centroid) > d) {
      n = -n;
      d = -d;
    }
    planes_.push_back({n, d});
  }
}

ConvexSolid ConvexSolid::box(const Eigen::Vector3d& centre, const Eigen::Vector3d& size,
                             double yaw_rad) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::vector<Eigen::Vector3d> v;
  for (int i = 0; i < 8; ++i) {
    Eigen::Vector3d c((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
    v.push_back(centre + R * c.cwiseProduct(size));
  }
  // Faces by corner bits: x-, x+, y-, y+, z-, z+.
  return ConvexSolid(std::move(v),
                     {{0, 2, 4}, {1, 3, 5}, {0, 1, 4}, {2, 3, 6}, {0, 1, 2}, {4, 5, 6}});
}

ConvexSolid ConvexSolid::wedge(const Eigen::Vector3d& foot, double length, double width,
                               double angle_rad, double yaw_rad) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double h = length * std::tan(angle_rad);
  const double w = 0.5 * width;
  // Local frame: x up the ramp, y across, z up; the foot edge on the x = 0 line.
  const Eigen::Vector3d local[6] = {{0, -w, 0}, {length, -w, 0}, {length, -w, h},
                                    {0, w, 0},  {length, w, 0},  {length, w, h}};
  std::vector<Eigen::Vector3d> v;
  for (const auto& p : local) v.push_back(foot + R * p);
  // Faces: bottom, back (x = length), slope, side y-, side y+.
  return ConvexSolid(std::move(v), {{0, 1, 3}, {1, 2, 4}, {0, 2, 3}, {0, 1, 2}, {3, 4, 5}});
}

ConvexSolid ConvexSolid::trianglePrism(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c, double z_base) {
  std::vector<Eigen::Vector3d> v = {
      a, b, c, {a.x(), a.y(), z_base}, {b.x(), b.y(), z_base}, {c.x(), c.y(), z_base}};
  return ConvexSolid(std::move(v), {{0, 1, 2}, {3, 4, 5}, {0, 1, 3}, {1, 2, 4}, {2, 0, 5}});
}

bool ConvexSolid::intersectRay(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max,
                               double& t_hit) const {
  double t_in = -std::numeric_limits<double>::infinity();
  double t_out = t_max;
  for (const Plane& p : planes_) {
    const double nd = p.n.dot(d);
    const double dist = p.d - p.n.dot(o);  // >= 0 inside this half-space
    if (std::abs(nd) < 1e-15) {
      if (dist < 0) return false;
      continue;
    }
    const double t = dist / nd;
    if (nd < 0) {
      t_in = std::max(t_in, t);
    } else {
      t_out = std::min(t_out, t);
    }
    if (t_in > t_out) return false;
  }
  if (!(t_in > 0.0) || t_in > t_out) return false;
  t_hit = t_in;
  return true;
}

bool ConvexSolid::columnInterval(double x, double y, double& z_lo, double& z_hi) const {
  if (!bounds_.containsXY(x, y)) return false;
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  for (const Plane& p : planes_) {
    const double rest = p.d - p.n.x() * x - p.n.y() * y;  // n.z * z <= rest
    if (std::abs(p.n.z()) < 1e-12) {
      if (rest < -1e-12) return false;
      continue;
    }
    const double z = rest / p.n.z();
    if (p.n.z() > 0) {
      hi = std::min(hi, z);
    } else {
      lo = std::max(lo, z);
    }
  }
  if (!(lo < hi)) return false;
  z_lo = lo;
  z_hi = hi;
  return true;
}

}  // namespace octotrav::scenarios
