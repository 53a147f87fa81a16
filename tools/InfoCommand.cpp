#include <cstdio>
#include <iostream>
#include <string>

#include "Commands.h"
#include "RobotParamsSource.h"
#include "octree_trav/TraversabilityMap.h"

namespace octotrav::cli {

namespace {

constexpr const char* kInfoHelp =
    R"(usage: octotrav info [--robot CONFIG] MAP.ot

Prints the map's resolution, bounds of known space and voxel counts, one "key: value" a line:
cell states of equation (2) over leaf nodes (free, occupied, unknown), surface voxels by
traversability state (traversable, non_traversable, unknown_surface) and touched voxels.
A file that is not a readable TravOcTree map fails with exit 2 and the reason.
)";

}  // namespace

int runInfo(const Args& args) {
  std::string robot, path;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (isHelpFlag(a)) {
      std::cout << kInfoHelp;
      return kExitOk;
    } else if (a == "--robot") {
      if (i + 1 >= args.size()) return failUsage("info", "--robot needs a value");
      robot = args[++i];
    } else if (a.size() > 1 && a[0] == '-') {
      return failUsage("info", "unknown option '" + a + "' (see octotrav info --help)");
    } else if (!path.empty()) {
      return failUsage("info", "one MAP.ot only, got '" + path + "' and '" + a + "'");
    } else {
      path = a;
    }
  }
  if (path.empty()) return failUsage("info", "MAP.ot is required (see octotrav info --help)");
  Result<RobotParams> params = loadRobotParams(robot);
  if (!params.isOk()) return failUsage("info", params.status().message());
  Result<std::unique_ptr<TraversabilityMap>> map = TraversabilityMap::load(path, params.value());
  if (!map.isOk()) return failUsage("info", map.status().message());

  const MapCounts c = map.value()->counts();
  std::printf("file: %s\ntree_type: %s\nresolution_m: %g\n", path.c_str(),
              map.value()->tree().getTreeType().c_str(), map.value()->resolution());
  std::printf("bounds_min_m: %.3f %.3f %.3f\nbounds_max_m: %.3f %.3f %.3f\n", c.min[0], c.min[1],
              c.min[2], c.max[0], c.max[1], c.max[2]);
  std::printf(
      "leaf_nodes: %zu\ninner_nodes: %zu\nfree_voxels: %zu\noccupied_voxels: %zu\n"
      "unknown_voxels: %zu\n",
      c.leaf_nodes, c.inner_nodes, c.free_voxels, c.occupied_voxels, c.unknown_voxels);
  std::printf(
      "surface_voxels: %zu\ntraversable: %zu\nnon_traversable: %zu\nunknown_surface: %zu\n"
      "touched: %zu\nmemory_bytes: %zu\n",
      c.surface_voxels, c.traversable, c.non_traversable, c.unknown_surface, c.touched,
      c.memory_bytes);
  return kExitOk;
}

}  // namespace octotrav::cli
