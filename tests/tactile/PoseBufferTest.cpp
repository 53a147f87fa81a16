#include "tactile_layer/PoseBuffer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tactile_layer/FlipperBuffer.h"

namespace octotrav::tactile {
namespace {

TEST(PoseBuffer, InterpolatesPositionAndSlerpsOrientation) {
  PoseBuffer b;
  ASSERT_TRUE(b.add(10.0, {0, 0, 0}, Eigen::Quaterniond::Identity()).isOk());
  const Eigen::Quaterniond q90(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  ASSERT_TRUE(b.add(10.5, {1, 2, 0}, q90).isOk());
  auto T = b.lookup(10.25);
  ASSERT_TRUE(T.isOk());
  EXPECT_NEAR(T->translation().x(), 0.5, 1e-12);
  EXPECT_NEAR(T->translation().y(), 1.0, 1e-12);
  const Eigen::AngleAxisd aa(T->linear());
  EXPECT_NEAR(aa.angle(), M_PI / 4, 1e-9);
  EXPECT_NEAR(aa.axis().z(), 1.0, 1e-9);
  // At a recorded stamp: that pose.
  EXPECT_NEAR(b.lookup(10.5)->translation().y(), 2.0, 1e-12);
}

TEST(PoseBuffer, RefusesAStampWithNoPoseNearEnough) {
  PoseBuffer::Config c;
  c.max_interval_s = 1.0;
  c.max_extrapolation_s = 0.05;
  PoseBuffer b(c);
  EXPECT_FALSE(b.lookup(1.0).isOk());
  ASSERT_TRUE(b.add(0.0, {0, 0, 0}, Eigen::Quaterniond::Identity()).isOk());
  ASSERT_TRUE(b.add(5.0, {5, 0, 0}, Eigen::Quaterniond::Identity()).isOk());
  auto gap = b.lookup(2.0);
  ASSERT_FALSE(gap.isOk());
  EXPECT_NE(gap.status().message().find("more than 1 s apart"), std::string::npos)
      << gap.status().message();
  EXPECT_TRUE(b.lookup(5.04).isOk());
  EXPECT_FALSE(b.lookup(5.2).isOk());
  EXPECT_FALSE(b.lookup(-0.2).isOk());
}

TEST(PoseBuffer, RefusesANonUnitQuaternion) {
  PoseBuffer b;
  const Status s = b.add(1.0, {0, 0, 0}, Eigen::Quaterniond(2, 0, 0, 0));
  ASSERT_FALSE(s.isOk());
  EXPECT_NE(s.message().find("quaternion norm"), std::string::npos);
  EXPECT_EQ(b.size(), 0u);
}

TEST(FlipperBuffer, InterpolatesOnTheShorterArc) {
  FlipperBuffer b;
  const double d = M_PI / 180;
  ASSERT_TRUE(b.add(0.0, {350 * d, 10 * d, 90 * d, 0}).isOk());
  ASSERT_TRUE(b.add(1.0, {10 * d, 30 * d, 270 * d, 0}).isOk());
  auto a = b.lookup(0.5);
  ASSERT_TRUE(a.isOk());
  EXPECT_NEAR(std::min((*a)[0], 2 * M_PI - (*a)[0]), 0.0, 1e-9);  // 350 -> 10 through 0
  EXPECT_NEAR((*a)[1], 20 * d, 1e-9);
  EXPECT_NEAR((*a)[2], 180 * d, 1e-9);  // exactly half way either way
  EXPECT_FALSE(b.lookup(3.0).isOk());
  EXPECT_FALSE(b.add(2.0, {std::nan(""), 0, 0, 0}).isOk());
}

}  // namespace
}  // namespace octotrav::tactile

namespace octotrav::tactile {
namespace {

TEST(PoseBuffer, KeepsAtMostMaxSizePoses) {
  PoseBuffer::Config c;
  c.max_size = 3;
  PoseBuffer b(c);
  for (int k = 0; k < 5; ++k)
    ASSERT_TRUE(b.add(0.1 * k, {double(k), 0, 0}, Eigen::Quaterniond::Identity()).isOk());
  EXPECT_EQ(b.size(), 3u);
  EXPECT_FALSE(b.lookup(0.0).isOk());  // dropped
  EXPECT_NEAR(b.lookup(0.25)->translation().x(), 2.5, 1e-12);
}

}  // namespace
}  // namespace octotrav::tactile
