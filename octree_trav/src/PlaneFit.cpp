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

void PlaneFitAccumulator::add(const Eigen::Vector3d& p, double w) {
  if (!(w > 0.0)) return;
  if (count_ == 0) origin_ = p;
  const Eigen::Vector3d q = p - origin_;
  s1_ += w * q;
  s2_ += w * q * q.transpose();
  w_ += w;
  ++count_;
}

bool PlaneFitAccumulator::solve(PlaneFit& out) const {
  if (count_ < 3 || !(w_ > 0.0)) return false;
  const Eigen::Vector3d mean = s1_ / w_;
  Eigen::Matrix3d cov = s2_ / w_ - mean * mean.transpose();
  cov = 0.5 * (cov + cov.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  if (es.info() != Eigen::Success) return false;
  out.centroid = mean + origin_;
  out.eigenvalues = es.eigenvalues();
  Eigen::Vector3d n = es.eigenvectors().col(0);
  if (n.z() < 0) n = -n;
  out.normal = n.normalized();
  out.weight = w_;
  return true;
}

}  // namespace octotrav
