#pragma once

#include <Eigen/Core>

namespace octotrav::tactile {

/// Contact-point counts and active areas of the paper's pads (equations (4) and (5)).
constexpr int kChassisRows = 15;
constexpr int kChassisCols = 15;
constexpr double kChassisSizeXm = 0.405;
constexpr double kChassisSizeYm = 0.305;
constexpr int kFlipperRows = 4;
constexpr int kFlipperCols = 4;

/// Where the contact points of one pad lie in the pad's own frame S: a rows x cols grid centred
/// on the frame's origin, row index along +x, column index along +y, the sensing surface at z = 0
/// (z_S is the pad's outward normal, as the robot's URDF defines the pad links). Cell (r, c) is the
/// centre of its share of the active area.
struct PadGeometry {
  int rows = 0;
  int cols = 0;
  double size_x_m = 0.0;
  double size_y_m = 0.0;

  int cells() const { return rows * cols; }
  double pitchX() const { return size_x_m / rows; }
  double pitchY() const { return size_y_m / cols; }
  double cellArea() const { return pitchX() * pitchY(); }
  /// p_S of contact point (r, c) [m, pad frame].
  Eigen::Vector3d contactPoint(int r, int c) const;
};

}  // namespace octotrav::tactile
