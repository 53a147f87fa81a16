#pragma once

#include <map>
#include <memory>
#include <string>

#include "octree_trav/RobotParams.h"
#include "octree_trav/Status.h"
#include "octree_trav/robot/RobotModel.h"

namespace octotrav::robot {

/// Everything the robot YAML describes: the core's RobotParams plus what only the layers
/// beside the core need (the kinematic model, the frame names, the flipper joints).
struct RobotDescription {
  RobotParams params;                                 ///< urdf_path/calibration_path absolute
  std::shared_ptr<const RobotModel> model;            ///< the URDF named by `urdf.file`
  std::string yaml_path;                              ///< absolute path of the YAML loaded
  std::string base_link;                              ///< base frame B (the URDF's root link)
  std::string lidar_link;                             ///< frame of the LiDAR's optical centre
  std::map<std::string, std::string> flipper_joints;  ///< "fl", "fr", "bl", "br" -> joint
};

/// Loads and validates the robot YAML and the URDF it names (see docs/robot.md for the
/// schema). Every problem is reported as a Status whose message names the file, the line and
/// the key: a missing required key, a value of the wrong type, an unknown key, weights not
/// summing to 1, a negative or zero length, a URDF that does not parse or lacks a link the YAML
/// names, a missing calibration file; then RobotParams::validate() is applied.
/// @retval kNotFound  the YAML, the URDF or the calibration file does not exist
/// @retval kBadFile   the YAML or the URDF does not parse
/// @retval kInvalidArgument  a key is missing, unknown, of the wrong type or out of range
Result<RobotDescription> loadRobotDescription(const std::string& yaml_path);

}  // namespace octotrav::robot
