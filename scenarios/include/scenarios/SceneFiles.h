#pragma once

#include <string>
#include <vector>

namespace octotrav::scenarios {

/// The folder of the shipped scene files, found relative to the running program (an install's
/// <prefix>/share/octotrav/scenarios next to <prefix>/bin), else the source tree's scenarios/
/// recorded at configure time; never the current directory.
std::string sceneDirectory();

/// The shipped scene files, sorted by name.
std::vector<std::string> listSceneFiles();

/// A scene argument as a path: an existing file as given, else a scene of sceneDirectory() by
/// name (with or without .yaml). Empty when neither exists.
std::string resolveSceneFile(const std::string& arg);

}  // namespace octotrav::scenarios
