#include "octree_trav/SymmetricEigen3.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

namespace octotrav {
namespace {

// Q diag(l) Q^T for a random rotation Q.
Eigen::Matrix3d withEigenvalues(const Eigen::Vector3d& l, std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  const Eigen::Quaterniond q = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized();
  const Eigen::Matrix3d r = q.toRotationMatrix();
  return r * l.asDiagonal() * r.transpose();
}

// Against Eigen's iterative solver: the same eigenvalues, and an eigenvector of the smallest
// (up to sign) wherever it is determined, i.e. the smallest eigenvalue stands apart. `smallest`
// bounds the smallest eigenvalue's error, `others` the others' (a double root of the deflated
// quadratic, as Eigen's closed form, is found to about the square root of the rounding).
void expectLikeIterative(const Eigen::Matrix3d& a, double smallest, double others) {
  const SymmetricEigen3 got = SymmetricEigen3::of(a);
  ASSERT_TRUE(got.ok);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> want(a);
  const Eigen::Vector3d wv = want.eigenvalues();
  const double scale = std::max(1e-300, std::abs(wv[2]));
  EXPECT_NEAR(got.values[0], wv[0], smallest * scale) << a;
  for (int i = 1; i < 3; ++i) EXPECT_NEAR(got.values[i], wv[i], others * scale) << a;
  EXPECT_NEAR(got.smallest_vector.norm(), 1.0, 1e-12);
  // A unit vector v is an eigenvector of the smallest eigenvalue as far as |A v - l0 v| says.
  const double residual = (a * got.smallest_vector - wv[0] * got.smallest_vector).norm();
  EXPECT_LT(residual, 1e3 * smallest * scale) << a;
  if (wv[1] - wv[0] > 1e-6 * scale) {
    EXPECT_GT(std::abs(got.smallest_vector.dot(want.eigenvectors().col(0))), 1.0 - 1e-9) << a;
  }
}

TEST(SymmetricEigen3, MatchesTheIterativeSolverOnPlanesOfEveryShape) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    // A floor patch: a thin third axis, from a mirror-flat floor to rubble.
    const double l2 = 0.01 + u(rng), l1 = l2 * (0.02 + 0.98 * u(rng));
    const double l0 = l1 * std::pow(10.0, -8.0 * u(rng));
    expectLikeIterative(withEigenvalues(Eigen::Vector3d(l0, l1, l2), rng), 1e-13, 1e-7);
  }
}

TEST(SymmetricEigen3, SolvesDegenerateMatrices) {
  std::mt19937 rng(12);
  // A point, a line (one LiDAR ring), a disc (exactly flat), a double middle eigenvalue, a
  // sphere, and nearly each of them.
  for (const Eigen::Vector3d& l :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(0, 1e-3, 2),
        Eigen::Vector3d(0, 1, 1), Eigen::Vector3d(1e-4, 1, 1), Eigen::Vector3d(1, 1, 1),
        Eigen::Vector3d(1, 1 + 1e-9, 1 + 2e-9), Eigen::Vector3d(1e-12, 2e-12, 3),
        Eigen::Vector3d(0.5, 0.5, 3)}) {
    expectLikeIterative(withEigenvalues(l, rng), 1e-8, 1e-7);
    expectLikeIterative(l.asDiagonal().toDenseMatrix(), 1e-8, 1e-7);
  }
}

TEST(SymmetricEigen3, RefusesWhatIsNotFinite) {
  Eigen::Matrix3d a = Eigen::Matrix3d::Identity();
  a(1, 2) = a(2, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(SymmetricEigen3::of(a).ok);
  a(1, 2) = a(2, 1) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(SymmetricEigen3::of(a).ok);
}

}  // namespace
}  // namespace octotrav
