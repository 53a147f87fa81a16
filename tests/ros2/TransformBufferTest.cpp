#include "server/ros2/TransformBuffer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace octotrav::ros2 {
namespace {

Rigid make(double x, double y, double z, double yaw) {
  Rigid r;
  r.t = {x, y, z};
  r.q = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return r;
}

double yawOf(const Rigid& r) {
  const Eigen::Vector3d x = r.q * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

TEST(TransformBuffer, ChainOfStaticAndDynamicEdgesIsInterpolated) {
  TransformBuffer tf;
  ASSERT_TRUE(tf.add("map", "odom", 0, make(1, 0, 0, 0), true).isOk());
  ASSERT_TRUE(tf.add("odom", "base_link", 10.0, make(0, 0, 0, 0), false).isOk());
  ASSERT_TRUE(tf.add("odom", "base_link", 12.0, make(2, 4, 0, M_PI / 2), false).isOk());
  ASSERT_TRUE(tf.add("base_link", "lidar", 0, make(0.5, 0, 1, 0), true).isOk());

  auto r = tf.lookup("map", "lidar", 11.0);
  ASSERT_TRUE(r) << r.status().message();
  // Halfway: odom->base at (1, 2, 0) yawed 45 deg; the lidar 0.5 m ahead of the base, 1 m up.
  const double c = std::sqrt(0.5);
  EXPECT_NEAR(r->t.x(), 1 + 1 + 0.5 * c, 1e-9);
  EXPECT_NEAR(r->t.y(), 2 + 0.5 * c, 1e-9);
  EXPECT_NEAR(r->t.z(), 1, 1e-9);
  EXPECT_NEAR(yawOf(r.value()), M_PI / 4, 1e-9);  // slerp, not a normalised lerp at 0.5 only
  auto q = tf.lookup("map", "lidar", 10.5);
  ASSERT_TRUE(q);
  EXPECT_NEAR(yawOf(q.value()), M_PI / 8, 1e-9);

  // The other way round is the inverse.
  auto inv = tf.lookup("lidar", "map", 11.0);
  ASSERT_TRUE(inv);
  const Rigid id = inv.value() * r.value();
  EXPECT_NEAR(id.t.norm(), 0, 1e-9);
  EXPECT_NEAR(std::abs(id.q.w()), 1, 1e-9);

  // Exactly at a sample, and at the ends of the range.
  EXPECT_TRUE(tf.lookup("map", "lidar", 10.0));
  EXPECT_TRUE(tf.lookup("map", "lidar", 12.0));
}

TEST(TransformBuffer, SiblingsMeetAtTheirCommonParent) {
  TransformBuffer tf;
  ASSERT_TRUE(tf.add("base", "left", 0, make(0, 1, 0, 0), true).isOk());
  ASSERT_TRUE(tf.add("base", "right", 0, make(0, -1, 0, 0), true).isOk());
  auto r = tf.lookup("left", "right", 5.0);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->t.y(), -2, 1e-12);
}

TEST(TransformBuffer, NeverExtrapolatesAndSaysWhy) {
  TransformBuffer tf;
  ASSERT_TRUE(tf.add("map", "base", 10.0, make(0, 0, 0, 0), false).isOk());
  ASSERT_TRUE(tf.add("map", "base", 11.0, make(1, 0, 0, 0), false).isOk());
  auto late = tf.lookup("map", "base", 11.5);
  ASSERT_FALSE(late);
  EXPECT_NE(late.status().message().find("no transform map -> base at 11.5 s (have 10 .. 11 s)"),
            std::string::npos)
      << late.status().message();
  EXPECT_FALSE(tf.lookup("map", "base", 9.0));

  auto unknown = tf.lookup("map", "camera", 10.5);
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.status().message().find("'camera'"), std::string::npos);

  ASSERT_TRUE(tf.add("world", "other", 0, make(0, 0, 0, 0), true).isOk());
  auto apart = tf.lookup("map", "other", 10.5);
  ASSERT_FALSE(apart);
  EXPECT_NE(apart.status().message().find("not connected"), std::string::npos);
}

TEST(TransformBuffer, OldSamplesLeaveTheCache) {
  TransformBuffer tf(2.0);
  for (int i = 0; i <= 10; ++i) ASSERT_TRUE(tf.add("map", "b", i, make(i, 0, 0, 0), false).isOk());
  EXPECT_FALSE(tf.lookup("map", "b", 5.0));
  auto r = tf.lookup("map", "b", 9.5);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->t.x(), 9.5, 1e-12);
}

TEST(TransformBuffer, BadTransformsAreRefused) {
  TransformBuffer tf(10.0, 2);
  Rigid bad = make(0, 0, 0, 0);
  bad.q.coeffs() *= 2.0;
  EXPECT_FALSE(tf.add("map", "a", 1, bad, false).isOk());
  Rigid nan = make(0, 0, 0, 0);
  nan.t.x() = std::nan("");
  EXPECT_FALSE(tf.add("map", "a", 1, nan, false).isOk());
  EXPECT_FALSE(tf.add("map", "map", 1, make(0, 0, 0, 0), false).isOk());
  EXPECT_FALSE(tf.add("", "a", 1, make(0, 0, 0, 0), false).isOk());
  EXPECT_FALSE(tf.add("map", "a", std::nan(""), make(0, 0, 0, 0), false).isOk());
  EXPECT_EQ(tf.frames(), 0u);
  EXPECT_TRUE(tf.add("map", "a", 1, make(0, 0, 0, 0), true).isOk());
  EXPECT_TRUE(tf.add("/map", "/b", 1, make(0, 0, 0, 0), true).isOk());  // leading '/' dropped
  EXPECT_TRUE(tf.lookup("b", "a", 3));
  EXPECT_FALSE(tf.add("map", "c", 1, make(0, 0, 0, 0), true).isOk());  // more than 2 frames
}

TEST(TransformBuffer, LoopIsRefusedNotFollowedForever) {
  TransformBuffer tf;
  ASSERT_TRUE(tf.add("a", "b", 0, make(0, 0, 0, 0), true).isOk());
  ASSERT_TRUE(tf.add("b", "a", 0, make(0, 0, 0, 0), true).isOk());
  EXPECT_FALSE(tf.lookup("c", "a", 0));
}

}  // namespace
}  // namespace octotrav::ros2
