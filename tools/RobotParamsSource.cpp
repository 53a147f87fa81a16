#include "RobotParamsSource.h"

#ifdef OCTOTRAV_HAVE_ROBOT_CONFIG
#include "octree_trav/robot/RobotConfig.h"
#endif

namespace octotrav::cli {

Result<RobotParams> loadRobotParams(const std::string& robot_path) {
#ifdef OCTOTRAV_HAVE_ROBOT_CONFIG
  const std::string path = robot_path.empty() ? robot::defaultRobotConfigPath() : robot_path;
  return robot::loadRobotConfig(path);
#else
  // Built without the YAML/URDF loader: the core's defaults are the shipped robot's values.
  if (!robot_path.empty()) {
    return Status::invalid("--robot '" + robot_path +
                           "': this build has no robot config loader (octotrav_robot)");
  }
  return RobotParams{};
#endif
}

void addRobotOption(CLI::App& app, std::string& robot_path) {
  app.add_option("--robot", robot_path, "robot YAML (default: the shipped tracked_rescue.yaml)")
      ->type_name("CONFIG");
}

}  // namespace octotrav::cli
