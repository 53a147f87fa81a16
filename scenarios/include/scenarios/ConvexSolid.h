#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "scenarios/Solid.h"

namespace octotrav::scenarios {

/// A convex polyhedron as the intersection of half-spaces n.x <= d (n unit, outwards).
/// Boxes, yawed boxes, ramps (wedges) and the prisms of a heightfield are all of this kind.
class ConvexSolid : public Solid {
 public:
  /// From vertices and faces (each face named by three of its vertices): the planes are
  /// oriented outwards by the vertices' centroid.
  ConvexSolid(std::vector<Eigen::Vector3d> vertices, const std::vector<std::array<int, 3>>& faces);

  /// A box of the given size centred at `centre`, turned by yaw_rad about the vertical.
  static ConvexSolid box(const Eigen::Vector3d& centre, const Eigen::Vector3d& size,
                         double yaw_rad);
  /// A ramp: its foot edge centred at `foot` (the low end, on the floor), rising along the
  /// direction yaw_rad at angle_rad over the horizontal run `length`, `width` wide, a solid
  /// wedge down to the foot's height.
  static ConvexSolid wedge(const Eigen::Vector3d& foot, double length, double width,
                           double angle_rad, double yaw_rad);
  /// A vertical prism under the triangle a, b, c down to z_base (a heightfield cell half).
  static ConvexSolid trianglePrism(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                   const Eigen::Vector3d& c, double z_base);

  Aabb bounds() const override { return bounds_; }
  bool intersectRay(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max,
                    double& t_hit) const override;
  bool columnInterval(double x, double y, double& z_lo, double& z_hi) const override;

 private:
  struct Plane {
    Eigen::Vector3d n;
    double d;
  };
  std::vector<Plane> planes_;
  Aabb bounds_;
};

}  // namespace octotrav::scenarios
