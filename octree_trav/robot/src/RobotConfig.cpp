#include "octree_trav/robot/RobotConfig.h"

#include "octree_trav/robot/RobotDescription.h"
#include "octree_trav/robot/internal/ConfigSearch.h"

#ifndef OCTOTRAV_SOURCE_CONFIG_DIR
#define OCTOTRAV_SOURCE_CONFIG_DIR ""
#endif

namespace octotrav::robot {

Result<RobotParams> loadRobotConfig(const std::string& yaml_path) {
  Result<RobotDescription> description = loadRobotDescription(yaml_path);
  if (!description) return description.status();
  return std::move(description->params);
}

std::string defaultRobotConfigPath() {
  // Relative to the program, never to the current directory: installed programs find
  // <prefix>/share/octotrav/config, build-tree programs the source tree's config/.
  return internal::firstExistingConfig(internal::robotConfigCandidates(
      internal::currentExecutablePath(), OCTOTRAV_SOURCE_CONFIG_DIR));
}

}  // namespace octotrav::robot
