#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "Commands.h"
#include "QueryFormat.h"
#include "RobotParamsSource.h"
#include "octree_trav/TraversabilityMap.h"

namespace octotrav::cli {

namespace {

constexpr const char* kQueryFooter =
    R"(Answers for places on the ground, one line per point in input order, no header:
  x y z state t sigma2 flags
The surface voxel of the point's column nearest to Z within the robot's clearance height
answers; x y z are its centre (three decimals), or the query point itself when none answers.
state is traversable, non_traversable or unknown; t (four decimals) and sigma2 (six decimals)
are nan when no surface voxel answers; flags is - or a comma list (touched, filled, inferred).
--json prints one object a line with keys x y z state t sigma2 flags (null for nan, flags a
list).

Options come before MAP.ot; everything after it is a coordinate, so negative numbers need no
quoting (octotrav query MAP.ot -1 -2 0). A coordinate that is not a finite number, a count not
divisible by three, or a point outside the octree's addressable range fails the whole command
(exit 2, nothing printed). A point outside the mapped area is unknown with exit 0.)";

struct QueryOptions {
  bool json = false;
  std::string robot, map_path;
  std::vector<std::string> coordinates;
};

int run(const QueryOptions& o) {
  const std::size_t n = o.coordinates.size();
  if (n == 0) return failUsage("query", "no point given: need X Y Z after MAP.ot");
  if (n % 3 != 0) {
    return failUsage("query", std::to_string(n) +
                                  " coordinates given, not a multiple of three (X Y Z per point)");
  }
  std::vector<double> coords(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (!parseFiniteDouble(o.coordinates[k], coords[k])) {
      return failUsage("query", "coordinate " + std::to_string(k + 1) + " '" + o.coordinates[k] +
                                    "' is not a finite number");
    }
  }

  Result<RobotParams> params = loadRobotParams(o.robot);
  if (!params.isOk()) return failUsage("query", params.status().message());
  Result<std::unique_ptr<TraversabilityMap>> map =
      TraversabilityMap::load(o.map_path, params.value());
  if (!map.isOk()) return failUsage("query", map.status().message());

  // Every point is answered before anything is printed: a bad point fails the whole command.
  std::vector<std::string> lines;
  lines.reserve(n / 3);
  for (std::size_t k = 0; k < n; k += 3) {
    Result<VoxelAnswer> a = map.value()->queryChecked(coords[k], coords[k + 1], coords[k + 2]);
    if (!a.isOk()) {
      return failUsage("query", "point " + std::to_string(k / 3 + 1) + ": " + a.status().message());
    }
    lines.push_back(o.json ? formatAnswerJson(a.value()) : formatAnswerText(a.value()));
  }
  for (const std::string& l : lines) std::cout << l << "\n";
  std::cout.flush();
  return kExitOk;
}

}  // namespace

Subcommand addQuery(CLI::App& program) {
  auto o = std::make_shared<QueryOptions>();
  CLI::App* app = program.add_subcommand("query", "traversability of places on the ground");
  app->footer(kQueryFooter);
  // From MAP.ot on every argument is positional: "-1" is a coordinate, not an option.
  app->positionals_at_end();
  app->add_flag("--json", o->json, "one JSON object a line");
  addRobotOption(*app, o->robot);
  app->add_option("MAP.ot", o->map_path, "the map")->type_name("")->required();
  app->add_option("POINTS", o->coordinates, "X Y Z [X Y Z ...]: the points [m]")
      ->type_name("")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  return {app, [o] { return run(*o); }};
}

}  // namespace octotrav::cli
