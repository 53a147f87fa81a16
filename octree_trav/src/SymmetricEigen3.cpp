#include "octree_trav/SymmetricEigen3.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace octotrav {

namespace {
constexpr int kMaxNewtonSteps = 12;
// Cross products of the rows below this (for a matrix scaled to trace 1) leave the eigenvector
// to rounding: the smallest eigenvalue is (nearly) a double one.
constexpr double kMinCross2 = 1e-18;

SymmetricEigen3 closedForm(const Eigen::Matrix3d& a) {
  SymmetricEigen3 r;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(a);
  if (es.info() != Eigen::Success || !es.eigenvalues().allFinite()) return r;
  r.values = es.eigenvalues();
  r.smallest_vector = es.eigenvectors().col(0).normalized();
  r.ok = r.smallest_vector.allFinite();
  return r;
}
}  // namespace

SymmetricEigen3 SymmetricEigen3::of(const Eigen::Matrix3d& a) {
  if (!a.allFinite()) return SymmetricEigen3{};
  const double trace = a(0, 0) + a(1, 1) + a(2, 2);
  if (!(trace > 0.0)) return closedForm(a);
  // Scaled to trace 1: the tolerances below are then relative to the matrix.
  const Eigen::Matrix3d b = a / trace;
  const double b00 = b(0, 0), b01 = b(0, 1), b02 = b(0, 2), b11 = b(1, 1), b12 = b(1, 2),
               b22 = b(2, 2);
  // lambda^3 - lambda^2 + m lambda - d: m the sum of the principal 2 x 2 minors, d the
  // determinant.
  const double m = b00 * b11 - b01 * b01 + b00 * b22 - b02 * b02 + b11 * b22 - b12 * b12;
  const double d =
      b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02);
  if (!(m > 0.0)) return closedForm(a);  // two eigenvalues 0 (rounded): a line or a point
  double lambda = 0.0;
  if (d > 0.0) {
    bool converged = false;
    for (int k = 0; k < kMaxNewtonSteps; ++k) {
      const double p = ((lambda - 1.0) * lambda + m) * lambda - d;
      const double dp = (3.0 * lambda - 2.0) * lambda + m;
      if (!(dp > 0.0)) break;
      const double step = p / dp;
      lambda -= step;
      if (std::abs(step) <= 1e-15 * lambda + 1e-300) {
        converged = true;
        break;
      }
    }
    if (!converged) return closedForm(a);
  }
  // The other two: the roots of the cubic divided by (x - lambda).
  const double s = 1.0 - lambda;
  const double prod = m - lambda * s;
  const double root = std::sqrt(std::max(0.0, s * s - 4.0 * prod));
  const double l2 = 0.5 * (s + root);
  const double l1 = l2 > 0.0 ? std::max(0.0, prod) / l2 : 0.0;
  // The eigenvector: orthogonal to the rows of b - lambda I, the longest of their cross products.
  const Eigen::Vector3d r0(b00 - lambda, b01, b02), r1(b01, b11 - lambda, b12),
      r2(b02, b12, b22 - lambda);
  const Eigen::Vector3d c01 = r0.cross(r1), c02 = r0.cross(r2), c12 = r1.cross(r2);
  const double n01 = c01.squaredNorm(), n02 = c02.squaredNorm(), n12 = c12.squaredNorm();
  const Eigen::Vector3d& best = n01 >= n02 ? (n01 >= n12 ? c01 : c12) : (n02 >= n12 ? c02 : c12);
  const double best_n = std::max({n01, n02, n12});
  if (!(best_n > kMinCross2)) return closedForm(a);
  SymmetricEigen3 r;
  r.values = Eigen::Vector3d(lambda, std::min(l1, l2), l2) * trace;
  r.smallest_vector = best / std::sqrt(best_n);
  r.ok = true;
  return r;
}

}  // namespace octotrav
