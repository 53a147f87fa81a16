#include <iostream>
#include <memory>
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

constexpr const char* kExportFooter =
    R"(Writes the map in other forms (atomically; at least one is needed, several may be given):
--png FILE --height Z gives the 2D projection for height Z [m] as a picture: green traversable
(brighter is lower cost t), red non-traversable, grey unknown, north (+y) up, with a scale bar
and a legend. --ply FILE gives the surface voxel centres as a binary PLY, coloured green
(t = 0) to red (t = 1), light grey uncertain. --color-ot FILE gives the occupied voxels as an
OctoMap ColorOcTree coloured the same way, which octovis and OctoMap's tools open without
OctoTrav. Progress notes go to stderr; stdout stays empty.)";

struct ExportOptions {
  std::string robot, map_path, png, ply, color_ot;
  std::optional<std::string> height, cell_pixels;  // as given, checked in run()
};

int run(const ExportOptions& o) {
  std::optional<double> height;
  int cell_pixels = 0;
  double d = 0;
  if (o.height) {
    if (!parseFiniteDouble(*o.height, d)) {
      return failUsage("export", "--height needs a finite number [m], got '" + *o.height + "'");
    }
    height = d;
  }
  if (o.cell_pixels) {
    if (!parseFiniteDouble(*o.cell_pixels, d) || d < 1 || d > 64 || d != static_cast<int>(d)) {
      return failUsage("export",
                       "--cell-pixels needs a whole number 1..64, got '" + *o.cell_pixels + "'");
    }
    cell_pixels = static_cast<int>(d);
  }
  if (o.png.empty() && o.ply.empty() && o.color_ot.empty()) {
    return failUsage("export", "nothing to export: give --png, --ply or --color-ot");
  }
  if (!o.png.empty() && !height) return failUsage("export", "--png needs --height Z [m]");
  if (o.png.empty() && height) return failUsage("export", "--height applies to --png only");

  Result<RobotParams> params = loadRobotParams(o.robot);
  if (!params.isOk()) return failUsage("export", params.status().message());
  Result<std::unique_ptr<TraversabilityMap>> loaded =
      TraversabilityMap::load(o.map_path, params.value());
  if (!loaded.isOk()) return failUsage("export", loaded.status().message());
  const TraversabilityMap& map = *loaded.value();

  if (!o.png.empty()) {
    const Grid2D grid = map.project(*height);
    image::GridPictureOptions opt;
    opt.cell_pixels = cell_pixels;
    opt.t_threshold = map.params().t_threshold;
    if (Status st = image::writeGridPng(grid, o.png, opt); !st.isOk()) {
      return failUsage("export", "--png '" + o.png + "': " + st.message());
    }
    std::cerr << "octotrav export: wrote " << o.png << " (" << grid.width << " x " << grid.rows
              << " cells)\n";
  }
  if (!o.ply.empty()) {
    Result<std::size_t> n = writeSurfacePly(map, o.ply);
    if (!n.isOk()) return failUsage("export", n.status().message());
    std::cerr << "octotrav export: wrote " << o.ply << " (" << n.value() << " surface voxels)\n";
  }
  if (!o.color_ot.empty()) {
    Result<std::size_t> n = writeColorOcTree(map, o.color_ot);
    if (!n.isOk()) return failUsage("export", n.status().message());
    std::cerr << "octotrav export: wrote " << o.color_ot << " (" << n.value() << " voxels)\n";
  }
  return kExitOk;
}

}  // namespace

Subcommand addExport(CLI::App& program) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* app =
      program.add_subcommand("export", "2D projection PNG, coloured PLY, OctoMap ColorOcTree");
  app->footer(kExportFooter);
  addRobotOption(*app, o->robot);
  app->add_option("--png", o->png, "the 2D projection for --height as a PNG picture")
      ->type_name("FILE");
  app->add_option("--height", o->height, "height of interest of --png [m]")->type_name("Z");
  app->add_option("--cell-pixels", o->cell_pixels,
                  "pixels per cell of --png, 1..64 (default: a map of about 800 pixels)")
      ->type_name("N");
  app->add_option("--ply", o->ply, "surface voxels as a coloured binary PLY")->type_name("FILE");
  app->add_option("--color-ot", o->color_ot, "occupied voxels as an OctoMap ColorOcTree")
      ->type_name("FILE");
  app->add_option("MAP.ot", o->map_path, "the map")->type_name("")->required();
  return {app, [o] { return run(*o); }};
}

}  // namespace octotrav::cli
