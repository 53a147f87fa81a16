#include "octree_trav/robot/internal/ConfigSearch.h"

#include <filesystem>
#include <system_error>

namespace octotrav::robot::internal {

namespace fs = std::filesystem;

namespace {
constexpr const char* kShippedRobot = "robots/tracked_rescue.yaml";
}

std::vector<std::string> robotConfigCandidates(const std::string& exe_path,
                                               const std::string& source_config_dir) {
  std::vector<std::string> out;
  if (!exe_path.empty()) {
    const fs::path exe_dir = fs::path(exe_path).parent_path();
    out.push_back(
        (exe_dir / ".." / "share" / "octotrav" / "config" / kShippedRobot).lexically_normal());
  }
  if (!source_config_dir.empty()) {
    out.push_back((fs::path(source_config_dir) / kShippedRobot).lexically_normal());
  }
  return out;
}

std::string firstExistingConfig(const std::vector<std::string>& candidates) {
  for (const auto& candidate : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) return candidate;
  }
  return candidates.empty() ? std::string() : candidates.front();
}

std::string currentExecutablePath() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.string();
}

}  // namespace octotrav::robot::internal
