#include "octree_trav/PlaneFit.h"

#include <algorithm>
#include <cmath>

#include "octree_trav/SymmetricEigen3.h"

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
  // The estimator solves one per surface voxel of every update.
  const SymmetricEigen3 es = SymmetricEigen3::of(cov);
  if (!es.ok) return false;
  out.centroid = mean + origin_;
  out.eigenvalues = es.values;
  Eigen::Vector3d n = es.smallest_vector;
  if (n.z() < 0) n = -n;
  out.normal = n;
  out.weight = w_;
  return true;
}

}  // namespace octotrav
