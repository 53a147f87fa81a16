#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/ConvexSolid.h"
#include "scenarios/CylinderSolid.h"

using Eigen::Vector3d;
using octotrav::scenarios::ConvexSolid;
using octotrav::scenarios::CylinderSolid;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST(SolidTest, BoxIsHitOnItsNearFace) {
  const ConvexSolid box = ConvexSolid::box(Vector3d(5, 0, 0.5), Vector3d(2, 2, 1), 0.0);
  double t = 0;
  ASSERT_TRUE(box.intersectRay(Vector3d(0, 0, 0.5), Vector3d(1, 0, 0), 100, t));
  EXPECT_NEAR(t, 4.0, 1e-12);
  EXPECT_FALSE(box.intersectRay(Vector3d(0, 0, 0.5), Vector3d(-1, 0, 0), 100, t));
  EXPECT_FALSE(box.intersectRay(Vector3d(0, 0, 0.5), Vector3d(1, 0, 0), 3.9, t)) << "beyond t_max";
  EXPECT_FALSE(box.intersectRay(Vector3d(0, 0, 2.0), Vector3d(1, 0, 0), 100, t)) << "passes over";
  EXPECT_FALSE(box.intersectRay(Vector3d(5, 0, 0.5), Vector3d(1, 0, 0), 100, t)) << "from inside";
}

TEST(SolidTest, YawedBoxColumnFollowsItsCorners) {
  // A 2 x 2 box turned by 45 deg reaches sqrt(2) along x, but not (0.9, 0.9).
  const ConvexSolid box = ConvexSolid::box(Vector3d(0, 0, 0.5), Vector3d(2, 2, 1), kPi / 4);
  double lo = 0, hi = 0;
  ASSERT_TRUE(box.columnInterval(1.4, 0.0, lo, hi));
  EXPECT_NEAR(lo, 0.0, 1e-12);
  EXPECT_NEAR(hi, 1.0, 1e-12);
  EXPECT_FALSE(box.columnInterval(0.9, 0.9, lo, hi));
}

TEST(SolidTest, WedgeTopRisesAtItsAngle) {
  const double a = 25 * kPi / 180;
  const ConvexSolid ramp = ConvexSolid::wedge(Vector3d(3, 0, 0), 3.0, 2.0, a, 0.0);
  double lo = 0, hi = 0;
  for (double x : {3.1, 4.0, 5.5}) {
    ASSERT_TRUE(ramp.columnInterval(x, 0.3, lo, hi)) << x;
    EXPECT_NEAR(hi, (x - 3) * std::tan(a), 1e-9) << x;
    EXPECT_NEAR(lo, 0.0, 1e-9);
  }
  EXPECT_FALSE(ramp.columnInterval(2.9, 0.0, lo, hi));
  EXPECT_FALSE(ramp.columnInterval(4.0, 1.1, lo, hi)) << "beside the ramp";
  // A wedge turned by 90 deg rises along +y.
  const ConvexSolid turned = ConvexSolid::wedge(Vector3d(0, 0, 1), 2.0, 1.0, a, kPi / 2);
  ASSERT_TRUE(turned.columnInterval(0.0, 1.0, lo, hi));
  EXPECT_NEAR(hi, 1.0 + std::tan(a), 1e-9);
}

TEST(SolidTest, TrianglePrismTopIsTheTrianglePlane) {
  const ConvexSolid p =
      ConvexSolid::trianglePrism(Vector3d(0, 0, 1), Vector3d(1, 0, 2), Vector3d(0, 1, 1), -1.0);
  double lo = 0, hi = 0;
  ASSERT_TRUE(p.columnInterval(0.25, 0.25, lo, hi));
  EXPECT_NEAR(hi, 1.25, 1e-9);
  EXPECT_NEAR(lo, -1.0, 1e-9);
  EXPECT_FALSE(p.columnInterval(0.8, 0.8, lo, hi)) << "outside the triangle";
  double t = 0;
  ASSERT_TRUE(p.intersectRay(Vector3d(0.25, 0.25, 5), Vector3d(0, 0, -1), 10, t));
  EXPECT_NEAR(t, 5 - 1.25, 1e-9);
}

TEST(SolidTest, CylinderSideAndCap) {
  const CylinderSolid c(2.0, 0.0, 0.5, 0.0, 1.0);
  double t = 0;
  ASSERT_TRUE(c.intersectRay(Vector3d(0, 0, 0.5), Vector3d(1, 0, 0), 10, t));
  EXPECT_NEAR(t, 1.5, 1e-9);
  ASSERT_TRUE(c.intersectRay(Vector3d(2, 0.1, 3), Vector3d(0, 0, -1), 10, t));
  EXPECT_NEAR(t, 2.0, 1e-9) << "top cap";
  EXPECT_FALSE(c.intersectRay(Vector3d(0, 0.6, 0.5), Vector3d(1, 0, 0), 10, t)) << "misses";
  double lo = 0, hi = 0;
  EXPECT_TRUE(c.columnInterval(2.3, 0.3, lo, hi));
  EXPECT_FALSE(c.columnInterval(2.4, 0.4, lo, hi));
}
