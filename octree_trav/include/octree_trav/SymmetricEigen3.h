#pragma once

#include <Eigen/Core>

namespace octotrav {

/// The eigenvalues of a symmetric positive semi-definite 3 x 3 matrix (a covariance), ascending,
/// and a unit eigenvector of the smallest: what a plane fit needs, for one matrix per surface
/// voxel of every update.
///
/// The smallest eigenvalue is the smallest root of the characteristic cubic, found by Newton's
/// method from 0: for a cubic whose roots are all real, the iterates rise monotonically to it,
/// and for a plane (a small eigenvalue well apart from the others) they are there in three or
/// four steps. The other two follow from the deflated quadratic, the eigenvector from cross
/// products of the rows of (A - lambda I). No trigonometry, which the closed form (Eigen's
/// computeDirect) spends most of its time in. Where the smallest eigenvalue is not well apart
/// (a line, a sphere), Newton's steps slow down or the cross products vanish: those matrices
/// are solved by Eigen's closed form instead.
struct SymmetricEigen3 {
  Eigen::Vector3d values = Eigen::Vector3d::Zero();  ///< ascending
  Eigen::Vector3d smallest_vector = Eigen::Vector3d::UnitZ();
  bool ok = false;  ///< false: the matrix was not finite

  /// `a` is read whole (both triangles); it should be symmetric.
  static SymmetricEigen3 of(const Eigen::Matrix3d& a);
};

}  // namespace octotrav
