#pragma once

#include <Eigen/Core>

namespace octotrav {

/// A weighted least-squares plane through points, by eigen decomposition of their weighted
/// covariance: the normal is the eigenvector of the smallest eigenvalue.
struct PlaneFit {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();      ///< unit, n.z() >= 0
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();  ///< ascending
  double weight = 0.0;

  /// Angle between the normal and the vertical [rad].
  double slope() const;
  /// RMS distance of the points to the plane [m] (sqrt of the smallest eigenvalue).
  double roughness() const;
  /// True when the points span an area, not a line: the middle eigenvalue is at least
  /// `ratio` times the largest.
  bool wellConditioned(double ratio) const;
};

/// Accumulates weighted points, then solves.
class PlaneFitAccumulator {
 public:
  void add(const Eigen::Vector3d& p, double w) {
    if (!(w > 0.0)) return;
    if (count_ == 0) origin_ = p;
    const Eigen::Vector3d q = p - origin_;
    s1_ += w * q;
    // Upper triangle only (the inner loop of every estimate); solve() mirrors it.
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j) s2_(i, j) += w * q[i] * q[j];
    w_ += w;
    ++count_;
  }
  /// The same for points already given relative to a point near them (a voxel's neighbours
  /// relative to the voxel): no shift. Not to be mixed with add() in one accumulator.
  void addRelative(double x, double y, double z, double w) {
    if (!(w > 0.0)) return;
    s1_ += w * Eigen::Vector3d(x, y, z);
    s2_(0, 0) += w * x * x;
    s2_(0, 1) += w * x * y;
    s2_(0, 2) += w * x * z;
    s2_(1, 1) += w * y * y;
    s2_(1, 2) += w * y * z;
    s2_(2, 2) += w * z * z;
    w_ += w;
    ++count_;
  }
  /// An accumulator holding given sums of points relative to a point near them (as
  /// addRelative() leaves them): s2 in its upper triangle.
  static PlaneFitAccumulator fromRelativeSums(double w, const Eigen::Vector3d& s1,
                                              const Eigen::Matrix3d& s2, int count) {
    PlaneFitAccumulator a;
    a.w_ = w;
    a.s1_ = s1;
    a.s2_ = s2;
    a.count_ = count;
    return a;
  }
  int count() const { return count_; }
  double weight() const { return w_; }
  /// Solves; returns false with fewer than 3 points or no weight.
  bool solve(PlaneFit& out) const;

 private:
  // Sums relative to the first point, for numerical stability far from the origin.
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d s1_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d s2_ = Eigen::Matrix3d::Zero();
  double w_ = 0.0;
  int count_ = 0;
};

}  // namespace octotrav
