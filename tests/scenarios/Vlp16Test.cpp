#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/ConvexSolid.h"
#include "scenarios/Vlp16.h"

using namespace octotrav::scenarios;
using Eigen::Vector3d;

namespace {
SolidBvh floorScene() {
  std::vector<std::unique_ptr<Solid>> s;
  s.push_back(std::make_unique<ConvexSolid>(
      ConvexSolid::box(Vector3d(0, 0, -0.1), Vector3d(120, 120, 0.2), 0)));
  return SolidBvh(std::move(s));
}
Eigen::Isometry3d at(double x, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, 0, z));
}
}  // namespace

TEST(Vlp16Test, FiresTheSensorsPattern) {
  Vlp16 sensor{Vlp16Config{}};
  ASSERT_EQ(sensor.directions().size(), 28800u);
  EXPECT_EQ(Vlp16Config{}.raysPerRevolution(), 28800);
  double el_min = 1, el_max = -1;
  for (const auto& d : sensor.directions()) {
    EXPECT_NEAR(d.norm(), 1.0, 1e-12);
    el_min = std::min(el_min, std::asin(d.z()));
    el_max = std::max(el_max, std::asin(d.z()));
  }
  EXPECT_NEAR(el_min * 180 / M_PI, -15.0, 1e-9);
  EXPECT_NEAR(el_max * 180 / M_PI, 15.0, 1e-9);
}

TEST(Vlp16Test, FloorReturnsLieOnTheFloorWithinTheNoise) {
  const SolidBvh scene = floorScene();
  Vlp16Config cfg;
  cfg.range_noise_m = 0.03;
  Vlp16 sensor(cfg);
  const Vlp16Scan scan = sensor.scan(
      scene, [](double) { return at(0, 0.45); }, 0.0);
  EXPECT_EQ(scan.rays, 28800u);
  // The 8 downward channels hit the floor (the -1 deg one within 100 m); the upward ones miss.
  EXPECT_EQ(scan.returns, 8u * 1800u);
  EXPECT_EQ(scan.points_sensor.size(), scan.returns);
  for (std::size_t i = 0; i < scan.points_sensor.size(); ++i) {
    const auto& p = scan.points_sensor[i];
    const Vector3d w = scan.T_W_S * Vector3d(p.x(), p.y(), p.z());
    // Range error +-3 cm along a ray descending at >= 1 deg moves z by under 3 cm.
    ASSERT_NEAR(w.z(), 0.0, 0.03) << i;
  }
}

TEST(Vlp16Test, SameSeedSameScanAndNoSurfaceNoReturn) {
  const SolidBvh scene = floorScene();
  Vlp16 a{Vlp16Config{}}, b{Vlp16Config{}};
  const auto pose = [](double) { return at(1, 0.5); };
  const Vlp16Scan sa = a.scan(scene, pose, 0.0), sb = b.scan(scene, pose, 0.0);
  ASSERT_EQ(sa.points_sensor.size(), sb.points_sensor.size());
  for (std::size_t i = 0; i < sa.points_sensor.size(); ++i) {
    ASSERT_EQ(sa.points_sensor[i].x(), sb.points_sensor[i].x());
  }
  // Above the floor's range nothing comes back.
  Vlp16Config short_range;
  short_range.max_range_m = 1.0;
  Vlp16 c(short_range);
  EXPECT_EQ(c.scan(scene, pose, 0.0).returns, 0u);
}

TEST(Vlp16Test, SkewDistortsAMovingScan) {
  const SolidBvh scene = floorScene();
  Vlp16Config cfg;
  cfg.range_noise_m = 0.0;
  cfg.skew = true;
  Vlp16 moving(cfg);
  // 10 m/s along x: the last firings of the revolution come from ~1 m further on.
  const Vlp16Scan s = moving.scan(
      scene, [](double t) { return at(10.0 * t, 0.45); }, 0.0);
  cfg.skew = false;
  Vlp16 still(cfg);
  const Vlp16Scan r = still.scan(
      scene, [](double t) { return at(10.0 * t, 0.45); }, 0.0);
  ASSERT_EQ(s.points_sensor.size(), r.points_sensor.size());
  double max_shift = 0;
  for (std::size_t i = 0; i < s.points_sensor.size(); ++i) {
    max_shift = std::max<double>(max_shift, (s.points_sensor[i] - r.points_sensor[i]).norm());
  }
  EXPECT_GT(max_shift, 0.8);
  EXPECT_LT(max_shift, 1.1);
}
