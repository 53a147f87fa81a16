#include <iostream>
#include <string>
#include <vector>

#include "Commands.h"
#include "QueryFormat.h"
#include "RobotParamsSource.h"
#include "octree_trav/TraversabilityMap.h"

namespace octotrav::cli {

namespace {

constexpr const char* kQueryHelp =
    R"(usage: octotrav query [--json] [--robot CONFIG] MAP.ot X Y Z [X Y Z ...]

Answers for places on the ground, one line per point in input order, no header:
  x y z state t sigma2 flags
The surface voxel of the point's column nearest to Z within the robot's clearance height
answers; x y z are its centre (three decimals), or the query point itself when none answers.
state is traversable, non_traversable or unknown; t (four decimals) and sigma2 (six decimals)
are nan when no surface voxel answers; flags is - or a comma list (touched, filled, inferred).
--json prints one object a line with keys x y z state t sigma2 flags (null for nan, flags a
list).

Options come before MAP.ot; everything after it is a coordinate, so negative numbers need no
quoting. A coordinate that is not a finite number, a count not divisible by three, or a point
outside the octree's addressable range fails the whole command (exit 2, nothing printed).
A point outside the mapped area is unknown with exit 0.
)";

}  // namespace

int runQuery(const Args& args) {
  bool json = false;
  std::string robot;
  std::size_t i = 0;
  for (; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (isHelpFlag(a)) {
      std::cout << kQueryHelp;
      return kExitOk;
    } else if (a == "--json") {
      json = true;
    } else if (a == "--robot") {
      if (i + 1 >= args.size()) return failUsage("query", "--robot needs a value");
      robot = args[++i];
    } else if (a.size() > 1 && a[0] == '-' && a[1] == '-') {
      return failUsage("query", "unknown option '" + a + "' (see octotrav query --help)");
    } else {
      break;
    }
  }
  if (i >= args.size()) return failUsage("query", "MAP.ot is required (see octotrav query --help)");
  const std::string map_path = args[i++];
  const std::size_t n = args.size() - i;
  if (n == 0) return failUsage("query", "no point given: need X Y Z after MAP.ot");
  if (n % 3 != 0) {
    return failUsage("query", std::to_string(n) +
                                  " coordinates given, not a multiple of three (X Y Z per point)");
  }
  std::vector<double> coords(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (!parseFiniteDouble(args[i + k], coords[k])) {
      return failUsage("query", "coordinate " + std::to_string(k + 1) + " '" + args[i + k] +
                                    "' is not a finite number");
    }
  }

  Result<RobotParams> params = loadRobotParams(robot);
  if (!params.isOk()) return failUsage("query", params.status().message());
  Result<std::unique_ptr<TraversabilityMap>> map =
      TraversabilityMap::load(map_path, params.value());
  if (!map.isOk()) return failUsage("query", map.status().message());

  // Every point is answered before anything is printed: a bad point fails the whole command.
  std::vector<std::string> lines;
  lines.reserve(n / 3);
  for (std::size_t k = 0; k < n; k += 3) {
    Result<VoxelAnswer> a = map.value()->queryChecked(coords[k], coords[k + 1], coords[k + 2]);
    if (!a.isOk()) {
      return failUsage("query", "point " + std::to_string(k / 3 + 1) + ": " + a.status().message());
    }
    lines.push_back(json ? formatAnswerJson(a.value()) : formatAnswerText(a.value()));
  }
  for (const std::string& l : lines) std::cout << l << "\n";
  std::cout.flush();
  return kExitOk;
}

}  // namespace octotrav::cli
