#pragma once

#include <string>
#include <vector>

namespace octotrav::robot::internal {

/// Where defaultRobotConfigPath() looks, in order, for a program at `exe_path`:
/// <exe_dir>/../share/octotrav/config/robots/tracked_rescue.yaml (install prefix, or a build
/// tree with an installed share/), then <source_config_dir>/robots/tracked_rescue.yaml (the
/// source tree recorded at configure time; skipped when empty).
std::vector<std::string> robotConfigCandidates(const std::string& exe_path,
                                               const std::string& source_config_dir);

/// The first candidate that is a regular file; the first candidate when none is (so that the
/// loader's "not found" message names a sensible place); "" when there are no candidates.
std::string firstExistingConfig(const std::vector<std::string>& candidates);

/// The running program's own path from /proc/self/exe; "" when it cannot be read.
std::string currentExecutablePath();

}  // namespace octotrav::robot::internal
