#include "scenarios/SceneFiles.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace octotrav::scenarios {

namespace fs = std::filesystem;

std::string sceneDirectory() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "octotrav" / "scenarios";
    if (fs::is_directory(installed, ec)) return installed.string();
  }
  return OCTOTRAV_SOURCE_SCENARIO_DIR;
}

std::vector<std::string> listSceneFiles() {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(sceneDirectory(), ec)) {
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string resolveSceneFile(const std::string& arg) {
  std::error_code ec;
  if (fs::is_regular_file(arg, ec)) return arg;
  if (arg.find('/') != std::string::npos) return "";
  for (const std::string& name : {arg, arg + ".yaml"}) {
    const fs::path p = fs::path(sceneDirectory()) / name;
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  return "";
}

}  // namespace octotrav::scenarios
