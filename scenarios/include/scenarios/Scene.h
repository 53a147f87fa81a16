#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "scenarios/Expectations.h"
#include "scenarios/RobotPath.h"
#include "scenarios/SolidBvh.h"
#include "scenarios/SurfaceKind.h"
#include "scenarios/TactileSpec.h"
#include "scenarios/Vlp16Config.h"

namespace octotrav::scenarios {

/// A height range of the scene scored on its own (a storey), with the height of interest of its
/// 2D projection.
struct LevelSpec {
  std::string name = "ground";
  double z_min = -std::numeric_limits<double>::infinity();  ///< ground at or above this [m]
  double z_max = std::numeric_limits<double>::infinity();   ///< and below this [m]
  double height = 0.0;                                      ///< projection height [m]
};

/// One scenario as its YAML file describes it: the world's solids, the robot's path, the
/// sensor, the map settings and the expectations (docs/scenarios.md has the schema).
struct Scene {
  std::string name;  ///< file name without .yaml
  std::string description;
  std::string file;  ///< the file it came from
  SceneKind kind = SceneKind::kTraversable;

  double resolution_m = 0.0;  ///< map resolution; 0: the robot config's
  double max_range_m = 0.0;   ///< insertion max range; 0: the robot config's

  Vlp16Config sensor;
  std::string sensor_link = "velodyne";           ///< URDF link of the sensor
  std::string footprint_link = "base_footprint";  ///< URDF link on the ground
  /// Used when the robot has no URDF with these links: sensor in the footprint frame.
  Eigen::Isometry3d sensor_mount = Eigen::Isometry3d(Eigen::Translation3d(0.10, 0.0, 0.45));

  RobotPath path;
  int test_scans = 0;             ///< scans of the short run under ctest; 0: the whole path
  double score_radius_m = 5.0;    ///< cells within this of the path are scored
  std::vector<LevelSpec> levels;  ///< at least one
  Expectations expect;            ///< fixed for the kind, tightened by the file
  TactileSpec tactile;            ///< simulated tactile pads (off by default)

  std::shared_ptr<const SolidBvh> solids;
  /// What each solid's top is, by the solid's index in the hierarchy's build order.
  std::vector<SurfaceKind> surfaces;
};

}  // namespace octotrav::scenarios
