#include "octree_trav/PlaneFit.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace octotrav {

double PlaneFit::slope() const { return std::acos(std::clamp(std::abs(normal.z()), 0.0, 1.0)); }

double PlaneFit::roughness() const { return std::sqrt(std::max(0.0, eigenvalues[0])); }

bool PlaneFit::wellConditioned(double ratio) const {
  return eigenvalues[2] > 0.0 && eigenvalues[1] >= ratio * eigenvalues[2];
}

bool PlaneFitAccumulator::solve(PlaneFit& out) const {
  if (count_ < 3 || !(w_ > 0.0)) return false;
  const Eigen::Vector3d mean = s1_ / w_;
  Eigen::Matrix3d s2 = s2_;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < i; ++j) s2(i, j) = s2(j, i);
  Eigen::Matrix3d cov = s2 / w_ - mean * mean.transpose();
  cov = 0.5 * (cov + cov.transpose());
  // The closed form for 3 x 3 (no iterations): the estimator solves one per voxel.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(cov);
  if (es.info() != Eigen::Success || !es.eigenvalues().allFinite()) return false;
  out.centroid = mean + origin_;
  out.eigenvalues = es.eigenvalues();
  Eigen::Vector3d n = es.eigenvectors().col(0);
  if (n.z() < 0) n = -n;
  out.normal = n.normalized();
  out.weight = w_;
  return true;
}

}  // namespace octotrav
