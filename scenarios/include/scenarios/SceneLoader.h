#pragma once

#include <string>

#include "octree_trav/Status.h"
#include "scenarios/Scene.h"

namespace octotrav::scenarios {

/// Reads a scene file (docs/scenarios.md, "Scene files"). Every problem is refused with a
/// message naming the file and the key: a missing or mistyped key, a path with fewer than two
/// way points, a speed that is not positive, an unknown solid, expectations looser than the
/// fixed ones of the scene's kind.
Result<Scene> loadScene(const std::string& path);

/// Same, from YAML text; `name` stands for the file in messages and names the scene.
Result<Scene> parseScene(const std::string& yaml_text, const std::string& name);

}  // namespace octotrav::scenarios
