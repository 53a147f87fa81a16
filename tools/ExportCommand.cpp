#include <iostream>
#include <optional>
#include <string>

#include "ColorOcTreeExport.h"
#include "Commands.h"
#include "PlyWriter.h"
#include "RobotParamsSource.h"
#include "octree_trav/TraversabilityMap.h"
#include "octree_trav/image/GridPicture.h"

namespace octotrav::cli {

namespace {

constexpr const char* kExportHelp =
    R"(usage: octotrav export [--robot CONFIG] MAP.ot [--png FILE --height Z [--cell-pixels N]]
                       [--ply FILE] [--color-ot FILE]

Writes the map in other forms (atomically; at least one is needed, several may be given):
  --png FILE --height Z  the 2D projection for height Z [m] as a picture: green traversable
                         (brighter is lower cost t), red non-traversable, grey unknown, north
                         (+y) up, with a scale bar and a legend; --cell-pixels sets pixels per
                         cell (default: chosen for a map of about 800 pixels)
  --ply FILE             surface voxel centres as a binary PLY, coloured green (t = 0) to red
                         (t = 1), light grey uncertain
  --color-ot FILE        occupied voxels as an OctoMap ColorOcTree coloured the same way, which
                         octovis and OctoMap's tools open without OctoTrav
Progress notes go to stderr; stdout stays empty.
)";

}  // namespace

int runExport(const Args& args) {
  std::string robot, map_path, png, ply, color_ot;
  std::optional<double> height;
  int cell_pixels = 0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (isHelpFlag(a)) {
      std::cout << kExportHelp;
      return kExitOk;
    }
    if (a == "--robot" || a == "--png" || a == "--ply" || a == "--color-ot" || a == "--height" ||
        a == "--cell-pixels") {
      if (i + 1 >= args.size()) return failUsage("export", a + " needs a value");
      const std::string& v = args[++i];
      if (a == "--robot") robot = v;
      if (a == "--png") png = v;
      if (a == "--ply") ply = v;
      if (a == "--color-ot") color_ot = v;
      double d = 0;
      if (a == "--height") {
        if (!parseFiniteDouble(v, d)) {
          return failUsage("export", "--height needs a finite number [m], got '" + v + "'");
        }
        height = d;
      }
      if (a == "--cell-pixels") {
        if (!parseFiniteDouble(v, d) || d < 1 || d > 64 || d != static_cast<int>(d)) {
          return failUsage("export", "--cell-pixels needs a whole number 1..64, got '" + v + "'");
        }
        cell_pixels = static_cast<int>(d);
      }
    } else if (a.size() > 1 && a[0] == '-') {
      return failUsage("export", "unknown option '" + a + "' (see octotrav export --help)");
    } else if (!map_path.empty()) {
      return failUsage("export", "one MAP.ot only, got '" + map_path + "' and '" + a + "'");
    } else {
      map_path = a;
    }
  }
  if (map_path.empty())
    return failUsage("export", "MAP.ot is required (see octotrav export --help)");
  if (png.empty() && ply.empty() && color_ot.empty()) {
    return failUsage("export", "nothing to export: give --png, --ply or --color-ot");
  }
  if (!png.empty() && !height) return failUsage("export", "--png needs --height Z [m]");
  if (png.empty() && height) return failUsage("export", "--height applies to --png only");

  Result<RobotParams> params = loadRobotParams(robot);
  if (!params.isOk()) return failUsage("export", params.status().message());
  Result<std::unique_ptr<TraversabilityMap>> loaded =
      TraversabilityMap::load(map_path, params.value());
  if (!loaded.isOk()) return failUsage("export", loaded.status().message());
  const TraversabilityMap& map = *loaded.value();

  if (!png.empty()) {
    const Grid2D grid = map.project(*height);
    image::GridPictureOptions opt;
    opt.cell_pixels = cell_pixels;
    opt.t_threshold = map.params().t_threshold;
    if (Status st = image::writeGridPng(grid, png, opt); !st.isOk()) {
      return failUsage("export", "--png '" + png + "': " + st.message());
    }
    std::cerr << "octotrav export: wrote " << png << " (" << grid.width << " x " << grid.rows
              << " cells)\n";
  }
  if (!ply.empty()) {
    Result<std::size_t> n = writeSurfacePly(map, ply);
    if (!n.isOk()) return failUsage("export", n.status().message());
    std::cerr << "octotrav export: wrote " << ply << " (" << n.value() << " surface voxels)\n";
  }
  if (!color_ot.empty()) {
    Result<std::size_t> n = writeColorOcTree(map, color_ot);
    if (!n.isOk()) return failUsage("export", n.status().message());
    std::cerr << "octotrav export: wrote " << color_ot << " (" << n.value() << " voxels)\n";
  }
  return kExitOk;
}

}  // namespace octotrav::cli
