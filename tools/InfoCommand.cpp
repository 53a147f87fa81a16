#include <array>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "Commands.h"
#include "RobotParamsSource.h"
#include "octree_trav/TraversabilityMap.h"
#include "octree_trav/util/JsonText.h"

namespace octotrav::cli {

namespace {

constexpr const char* kInfoFooter =
    R"(Prints the map's resolution, bounds of known space and voxel counts, one "key: value" a
line: cell states of equation (2) over leaf nodes (free, occupied, unknown), surface voxels by
traversability state (traversable, non_traversable, unknown_surface) and touched voxels.
--json prints the same keys as one JSON object (bounds as [x, y, z]).
A file that is not a readable TravOcTree map fails with exit 2 and the reason.)";

struct InfoOptions {
  std::string robot, path;
  bool json = false;
};

/// One line of the answer, as text and as a JSON value.
struct Field {
  std::string key, text, json;
};

std::string format(const char* pattern, double a, double b, double c) {
  char buf[128];
  std::snprintf(buf, sizeof buf, pattern, a, b, c);
  return buf;
}

Field number(const std::string& key, std::size_t n) {
  return {key, std::to_string(n), std::to_string(n)};
}

Field point(const std::string& key, const std::array<double, 3>& p) {
  return {key, format("%.3f %.3f %.3f", p[0], p[1], p[2]),
          format("[%.3f,%.3f,%.3f]", p[0], p[1], p[2])};
}

std::vector<Field> describe(const std::string& path, const TraversabilityMap& map) {
  const MapCounts c = map.counts();
  const std::string tree_type = map.tree().getTreeType();
  char resolution[32];
  std::snprintf(resolution, sizeof resolution, "%g", map.resolution());
  return {{"file", path, util::jsonString(path)},
          {"tree_type", tree_type, util::jsonString(tree_type)},
          {"resolution_m", resolution, resolution},
          point("bounds_min_m", {c.min[0], c.min[1], c.min[2]}),
          point("bounds_max_m", {c.max[0], c.max[1], c.max[2]}),
          number("leaf_nodes", c.leaf_nodes),
          number("inner_nodes", c.inner_nodes),
          number("free_voxels", c.free_voxels),
          number("occupied_voxels", c.occupied_voxels),
          number("unknown_voxels", c.unknown_voxels),
          number("surface_voxels", c.surface_voxels),
          number("traversable", c.traversable),
          number("non_traversable", c.non_traversable),
          number("unknown_surface", c.unknown_surface),
          number("touched", c.touched),
          number("memory_bytes", c.memory_bytes)};
}

int run(const InfoOptions& o) {
  Result<RobotParams> params = loadRobotParams(o.robot);
  if (!params.isOk()) return failUsage("info", params.status().message());
  Result<std::unique_ptr<TraversabilityMap>> map = TraversabilityMap::load(o.path, params.value());
  if (!map.isOk()) return failUsage("info", map.status().message());
  const std::vector<Field> fields = describe(o.path, *map.value());
  if (o.json) {
    std::string line = "{";
    for (const Field& f : fields) {
      line += (line.size() > 1 ? "," : "") + util::jsonString(f.key) + ":" + f.json;
    }
    std::cout << line << "}\n";
  } else {
    for (const Field& f : fields) std::cout << f.key << ": " << f.text << "\n";
  }
  std::cout.flush();
  return kExitOk;
}

}  // namespace

Subcommand addInfo(CLI::App& program) {
  auto o = std::make_shared<InfoOptions>();
  CLI::App* app = program.add_subcommand("info", "resolution, bounds and voxel counts of a map");
  app->footer(kInfoFooter);
  addRobotOption(*app, o->robot);
  app->add_flag("--json", o->json, "one JSON object instead of key: value lines");
  app->add_option("MAP.ot", o->path, "the map")->type_name("")->required();
  return {app, [o] { return run(*o); }};
}

}  // namespace octotrav::cli
