#pragma once

#include <gtest/gtest.h>
#include <octomap/Pointcloud.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "octree_trav/RobotParams.h"
#include "octree_trav/TraversabilityMap.h"
#include "octree_trav/robot/RobotConfig.h"
#include "octree_trav/robot/RobotModel.h"
#include "tactile_layer/PadCalibration.h"
#include "tactile_layer/TactileFrame.h"

namespace octotrav::tactile::test {

inline std::string dataPath(const std::string& name) {
  return std::string(OCTOTRAV_TACTILE_TEST_DATA) + "/" + name;
}

/// The calibration fixture (a copy of Table I).
inline PadCalibration fixtureCalibration() {
  auto c = PadCalibration::loadCsv(dataPath("table1.csv"));
  EXPECT_TRUE(c.isOk()) << c.status().message();
  return c.value();
}

/// The shipped robot config (config/robots/tracked_rescue.yaml and its URDF).
inline RobotParams shippedParams() {
  auto p = robot::loadRobotConfig(robot::defaultRobotConfigPath());
  EXPECT_TRUE(p.isOk()) << p.status().message();
  return p.isOk() ? p.value() : RobotParams();
}

inline std::shared_ptr<const robot::RobotModel> shippedModel(const RobotParams& params) {
  auto m = robot::RobotModel::fromUrdfFile(params.urdf_path);
  EXPECT_TRUE(m.isOk()) << m.status().message();
  return m.isOk() ? m.value() : nullptr;
}

inline const TactileModuleParams& moduleNamed(const RobotParams& p, const std::string& name) {
  for (const auto& m : p.tactile_modules)
    if (m.name == name) return m;
  ADD_FAILURE() << "no module " << name;
  return p.tactile_modules.front();
}

/// A module frame of the named pad with every contact point at `raw`.
inline ModuleFrame uniformFrame(const RobotParams& p, const std::string& pad, double stamp_s,
                                double raw) {
  const TactileModuleParams& m = moduleNamed(p, pad);
  ModuleFrame f;
  f.module_id = m.id;
  f.stamp_s = stamp_s;
  f.rows = m.rows;
  f.cols = m.cols;
  f.raw.assign(static_cast<std::size_t>(m.rows * m.cols), raw);
  return f;
}

/// Flat ground whose top face is at z = 0.05 m (the voxels of z in [0, 0.05) occupied), seen by
/// a sensor 3 m above (0, 0): endpoints every 0.025 m over |x|, |y| <= 1.5 m, except inside
/// the hole [hx0, hx1] x [hy0, hy1] when given (the blind spot under the robot).
inline std::unique_ptr<TraversabilityMap> flatGroundMap(const RobotParams& params, double hx0 = 0,
                                                        double hx1 = 0, double hy0 = 0,
                                                        double hy1 = 0) {
  auto map = std::make_unique<TraversabilityMap>(params);
  octomap::Pointcloud cloud;
  for (int i = -60; i < 60; ++i) {
    for (int j = -60; j < 60; ++j) {
      const double x = (i + 0.5) * 0.025, y = (j + 0.5) * 0.025;
      if (x >= hx0 && x <= hx1 && y >= hy0 && y <= hy1) continue;
      cloud.push_back(static_cast<float>(x), static_cast<float>(y), 0.02f);
    }
  }
  auto st = map->insertScanWorld(cloud, octomap::point3d(0.f, 0.f, 3.0f));
  EXPECT_TRUE(st.isOk()) << st.status().message();
  return map;
}

}  // namespace octotrav::tactile::test
