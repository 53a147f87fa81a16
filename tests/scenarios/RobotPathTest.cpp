#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/RobotPath.h"

using octotrav::scenarios::RobotPath;
using octotrav::scenarios::Waypoint;

TEST(RobotPathTest, TimesPositionsAndDistances) {
  // 4 m at 1 m/s, then 3 m at 0.5 m/s.
  const RobotPath p({{0, 0, 0, 1.0}, {4, 0, 1, 0.5}, {4, 3, 1, 0.5}});
  EXPECT_NEAR(p.duration(), 10.0, 1e-12);
  EXPECT_NEAR(p.length(), 7.0, 1e-12);
  auto s = p.at(2.0);
  EXPECT_NEAR(s.x, 2.0, 1e-12);
  EXPECT_NEAR(s.z_hint, 0.5, 1e-12);
  EXPECT_NEAR(s.yaw_rad, 0.0, 1e-12);
  s = p.at(6.0);
  EXPECT_NEAR(s.y, 1.0, 1e-12);
  EXPECT_NEAR(s.yaw_rad, M_PI / 2, 1e-12);
  s = p.at(99.0);
  EXPECT_NEAR(s.y, 3.0, 1e-12) << "stays at the end";
  EXPECT_NEAR(p.distanceTo(2, 2), 2.0, 1e-12);
  EXPECT_NEAR(p.distanceTo(6, 3), 2.0, 1e-12);
  // Driven only until t = 2 s: the path ends at x = 2.
  EXPECT_NEAR(p.distanceTo(4, 0, 2.0), 2.0, 1e-12);
}
