#pragma once

#include <string>

#include "octree_trav/RobotParams.h"
#include "octree_trav/Status.h"

namespace octotrav::robot {

/// Loads the robot YAML (and checks the URDF it names), validating on load: a missing key, a
/// wrong type, weights not summing to 1, a negative radius -> a message naming the key and file.
/// Relative paths in the YAML (urdf, calibration) are taken relative to the YAML's folder and
/// stored absolute in the result.
Result<RobotParams> loadRobotConfig(const std::string& yaml_path);

/// The shipped config/robots/tracked_rescue.yaml, found relative to the running program (build
/// tree: the source tree's config/ recorded at configure time or <bin>/../share/octotrav/config;
/// install prefix: <prefix>/share/octotrav/config), never relative to the current directory.
std::string defaultRobotConfigPath();

}  // namespace octotrav::robot
