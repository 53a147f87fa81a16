#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "BaselineOctomap.h"
#include "Commands.h"
#include "PointCloudReader.h"
#include "RobotParamsSource.h"
#include "ScanGraphReader.h"
#include "ScanSequence.h"
#include "SensorPose.h"
#include "octree_trav/TraversabilityMap.h"

#ifdef OCTOTRAV_HAVE_TACTILE_TOOLS
#include "tactile_layer/SequenceRecords.h"
#endif

namespace octotrav::cli {

namespace {

constexpr const char* kBuildHelp =
    R"(usage: octotrav build [--robot CONFIG] [--resolution M] [--max-range M] [--voxel M]
                      [--pose x,y,z,qw,qx,qy,qz]... [--skip-bad] [--baseline-octomap]
                      --out MAP.ot INPUT...

Builds a traversability map from scans and writes it to MAP.ot (atomically).
INPUT is a scan sequence folder (poses.csv + PCD, PLY or KITTI .bin files in the sensor frame),
an OctoMap .graph scan graph, or PCD/PLY/.bin files in the sensor frame placed by --pose (one
--pose for all files, or one per file in order). A .bin file is KITTI's Velodyne format:
float32 x, y, z, remission per point, little endian, no header.

  --robot CONFIG       robot YAML (default: the shipped tracked_rescue.yaml)
  --resolution M       voxel edge [m] (default: the robot config's)
  --max-range M        endpoints farther than M [m] from the sensor only clear space
  --voxel M            voxel-grid downsampling of each scan before insertion [m]
  --skip-bad           go on past unreadable scans and bad poses.csv rows, counting them
  --baseline-octomap   also time plain octomap::OcTree::insertPointCloud on the same points
  --out MAP.ot         output map (required)

A progress line is drawn on stderr when it is a terminal. The summary (key: value lines) goes
to stderr: the result of build is the map file, stdout stays empty.
Exit 0 ok, 2 bad usage or input.
)";

struct BuildOptions {
  std::string robot, out;
  std::optional<double> resolution, max_range;
  double voxel = 0;
  bool skip_bad = false, baseline = false;
  std::vector<std::string> poses, inputs;
};

enum class InputKind { kSequence, kGraph, kCloud };

struct Totals {
  std::size_t scans = 0, skipped = 0, points_in = 0, points_used = 0;
  std::size_t nonfinite = 0, no_return = 0, out_of_range = 0, beyond_max_range = 0;
  std::size_t voxel_grid_merged = 0;
  double seconds_insert = 0, seconds_trav = 0, seconds_total = 0;
};

class Builder {
 public:
  Builder(const BuildOptions& o, TraversabilityMap& map) : o_(o), map_(map) {}

  // Returns false when the build must stop (a bad scan without --skip-bad).
  bool insert(const std::string& where, const octomap::Pointcloud& points,
              const octomap::pose6d& pose) {
    const auto t0 = std::chrono::steady_clock::now();
    Result<ScanInsertStats> r = map_.insertScan(points, pose);
    totals_.seconds_total +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!r.isOk()) return bad(where, r.status().message());
    const ScanInsertStats& s = r.value();
    ++totals_.scans;
    totals_.points_in += s.points_in;
    totals_.points_used += s.points_used;
    totals_.nonfinite += s.dropped_nonfinite;
    totals_.no_return += s.dropped_no_return;
    totals_.out_of_range += s.refused_out_of_range;
    totals_.beyond_max_range += s.beyond_max_range;
    totals_.seconds_insert += s.seconds_insert;
    totals_.seconds_trav += s.seconds_traversability;
    if (o_.baseline) baseline_.addScan(points, pose);
    progress(where);
    return true;
  }

  bool insertFile(const std::string& path, const octomap::pose6d& pose) {
    Result<LoadedCloud> cloud = readPointCloud(path, o_.voxel);
    if (!cloud.isOk()) return bad(path, cloud.status().message());
    totals_.nonfinite += cloud->removed_nonfinite;
    totals_.no_return += cloud->removed_no_return;
    totals_.points_in += cloud->removed_nonfinite + cloud->removed_no_return;
    totals_.voxel_grid_merged += cloud->removed_by_voxel_grid;
    totals_.points_in += cloud->removed_by_voxel_grid;
    return insert(path, cloud->points, pose);
  }

  bool bad(const std::string& where, const std::string& message) {
    endProgress();
    if (!o_.skip_bad) {
      std::cerr << "octotrav build: " << message
                << (message.find(where) == std::string::npos ? " (" + where + ")" : "")
                << "\n(use --skip-bad to go on past bad scans)\n";
      return false;
    }
    ++totals_.skipped;
    std::cerr << "octotrav build: skipped: " << message << "\n";
    return true;
  }

  void progress(const std::string& where) {
    if (!stderrIsTerminal()) return;
    std::fprintf(stderr, "\r\033[Kscan %zu (%zu skipped): %s, %zu points", totals_.scans,
                 totals_.skipped, where.c_str(), totals_.points_used);
    std::fflush(stderr);
    progress_drawn_ = true;
  }
  void endProgress() {
    if (progress_drawn_) std::fputc('\n', stderr);
    progress_drawn_ = false;
  }

  const Totals& totals() const { return totals_; }
  const BaselineOctomap& baseline() const { return baseline_; }

 private:
  const BuildOptions& o_;
  TraversabilityMap& map_;
  Totals totals_;
  BaselineOctomap baseline_;
  bool progress_drawn_ = false;
};

// Parses the command line; returns an exit code when it must stop (help or bad usage).
std::optional<int> parseOptions(const Args& args, BuildOptions& o) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= args.size()) return false;
      out = args[++i];
      return true;
    };
    std::string v, err;
    if (isHelpFlag(a)) {
      std::cout << kBuildHelp;
      return kExitOk;
    } else if (a == "--robot" || a == "--out" || a == "--pose" || a == "--resolution" ||
               a == "--max-range" || a == "--voxel") {
      if (!value(v)) return failUsage("build", a + " needs a value");
      if (a == "--robot") o.robot = v;
      if (a == "--out") o.out = v;
      if (a == "--pose") o.poses.push_back(v);
      double d = 0;
      if (a == "--resolution" || a == "--max-range" || a == "--voxel") {
        if (!parsePositiveOption(a, v, d, err)) return failUsage("build", err);
        if (a == "--resolution") o.resolution = d;
        if (a == "--max-range") o.max_range = d;
        if (a == "--voxel") o.voxel = d;
      }
    } else if (a == "--skip-bad") {
      o.skip_bad = true;
    } else if (a == "--baseline-octomap") {
      o.baseline = true;
    } else if (a.size() > 1 && a[0] == '-') {
      return failUsage("build", "unknown option '" + a + "' (see octotrav build --help)");
    } else {
      o.inputs.push_back(a);
    }
  }
  if (o.out.empty()) return failUsage("build", "--out MAP.ot is required");
  if (o.inputs.empty()) return failUsage("build", "no INPUT given (see octotrav build --help)");
  return std::nullopt;
}

Result<InputKind> classify(const std::string& input) {
  struct stat st {};
  if (::stat(input.c_str(), &st) != 0) return Status::notFound("input '" + input + "' not found");
  if (S_ISDIR(st.st_mode)) return InputKind::kSequence;
  if (endsWith(input, ".graph")) return InputKind::kGraph;
  if (endsWith(input, ".pcd") || endsWith(input, ".ply") || endsWith(input, ".PCD") ||
      endsWith(input, ".PLY") || isKittiScan(input)) {
    return InputKind::kCloud;
  }
  return Status::invalid("input '" + input +
                         "' is neither a scan sequence folder, a .graph scan graph nor a "
                         ".pcd/.ply/.bin file");
}

// Tactile and flipper records of a sequence folder, when the tactile layer is in this build.
bool fuseRecords(const std::string& folder, TraversabilityMap& map) {
#ifdef OCTOTRAV_HAVE_TACTILE_TOOLS
  auto fused = octotrav::tactile::fuseSequenceRecords(folder, map.params(), map);
  if (!fused.isOk()) {
    std::cerr << "octotrav build: tactile records of '" << folder
              << "': " << fused.status().message() << "\n";
    return false;
  }
  if (!fused.value().summary.empty()) std::cerr << fused.value().summary << "\n";
#else
  (void)folder;
  (void)map;
#endif
  return true;
}

void printSummary(const Totals& t, const TraversabilityMap& map, const BuildOptions& o,
                  const Builder& builder) {
  const MapCounts c = map.counts();
  auto rate = [](double points, double s) { return s > 0 ? points / s : 0.0; };
  std::fprintf(stderr,
               "scans: %zu\nscans_skipped: %zu\npoints_read: %zu\npoints_inserted: %zu\n"
               "points_dropped_nonfinite: %zu\npoints_dropped_no_return: %zu\n"
               "points_refused_out_of_range: %zu\npoints_beyond_max_range: %zu\n"
               "points_merged_by_voxel_grid: %zu\n",
               t.scans, t.skipped, t.points_in, t.points_used, t.nonfinite, t.no_return,
               t.out_of_range, t.beyond_max_range, t.voxel_grid_merged);
  std::fprintf(stderr,
               "resolution_m: %g\nmax_range_m: %g\nseconds: %.3f\npoints_per_second: %.0f\n"
               "seconds_ray_casting: %.3f\nseconds_traversability: %.3f\n",
               map.resolution(), map.params().max_range_m, t.seconds_total,
               rate(t.points_used, t.seconds_total), t.seconds_insert, t.seconds_trav);
  const double share = c.surface_voxels ? static_cast<double>(c.traversable) / c.surface_voxels : 0;
  std::fprintf(stderr,
               "voxels: %zu\nleaf_nodes: %zu\nsurface_voxels: %zu\ntraversable_share: %.3f\n",
               map.index().size(), c.leaf_nodes, c.surface_voxels, share);
  if (o.baseline) {
    const BaselineOctomap::Timing b = builder.baseline().run(map.params());
    std::fprintf(stderr,
                 "baseline_octomap_points: %zu\nbaseline_octomap_seconds: %.3f\n"
                 "baseline_octomap_points_per_second: %.0f\nbaseline_octomap_leaf_nodes: %zu\n",
                 b.points, b.seconds, rate(b.points, b.seconds), b.leaf_nodes);
  }
  std::fprintf(stderr, "map: %s\n", o.out.c_str());
}

}  // namespace

int runBuild(const Args& args) {
  BuildOptions o;
  if (std::optional<int> stop = parseOptions(args, o)) return *stop;

  Result<RobotParams> loaded = loadRobotParams(o.robot);
  if (!loaded.isOk()) return failUsage("build", loaded.status().message());
  RobotParams params = loaded.value();
  if (o.resolution) params.resolution_m = *o.resolution;
  if (o.max_range) params.max_range_m = *o.max_range;
  if (Status v = params.validate(); !v.isOk()) return failUsage("build", v.message());

  // Classify every input and check the poses of loose files before any work is done.
  std::vector<InputKind> kinds;
  std::size_t clouds = 0;
  for (const std::string& in : o.inputs) {
    Result<InputKind> k = classify(in);
    if (!k.isOk()) return failUsage("build", k.status().message());
    kinds.push_back(k.value());
    if (k.value() == InputKind::kCloud) ++clouds;
  }
  std::vector<octomap::pose6d> cloud_poses;
  for (const std::string& p : o.poses) {
    Result<octomap::pose6d> pose = parseSensorPose(p);
    if (!pose.isOk()) return failUsage("build", "--pose '" + p + "': " + pose.status().message());
    cloud_poses.push_back(pose.value());
  }
  if (clouds > 0 && cloud_poses.size() != 1 && cloud_poses.size() != clouds) {
    return failUsage("build", std::to_string(clouds) +
                                  " PCD/PLY file(s) need one --pose for all "
                                  "or one per file, got " +
                                  std::to_string(cloud_poses.size()));
  }
  if (clouds == 0 && !cloud_poses.empty()) {
    return failUsage("build", "--pose applies to PCD/PLY inputs only");
  }

  std::unique_ptr<TraversabilityMap> map;
  try {
    map = std::make_unique<TraversabilityMap>(params);
  } catch (const std::exception& e) {
    return failUsage("build", e.what());
  }
  // Offline, nobody reads the map before the end: one traversability update for all scans.
  map->setRefreshEvery(0);
  Builder builder(o, *map);
  std::size_t cloud_index = 0;
  for (std::size_t i = 0; i < o.inputs.size(); ++i) {
    const std::string& in = o.inputs[i];
    if (kinds[i] == InputKind::kCloud) {
      const octomap::pose6d& pose =
          cloud_poses.size() == 1 ? cloud_poses[0] : cloud_poses[cloud_index];
      ++cloud_index;
      if (!builder.insertFile(in, pose)) return kExitBadInput;
    } else if (kinds[i] == InputKind::kGraph) {
      Result<std::unique_ptr<octomap::ScanGraph>> graph = readScanGraph(in);
      if (!graph.isOk()) return failUsage("build", graph.status().message());
      std::size_t n = 0;
      for (const octomap::ScanNode* node : *graph.value()) {
        const std::string where = in + " scan " + std::to_string(n++);
        if (!builder.insert(where, *node->scan, node->pose)) return kExitBadInput;
      }
    } else {
      Result<std::vector<SequenceEntry>> seq = readScanSequence(in);
      if (!seq.isOk()) return failUsage("build", seq.status().message());
      for (const SequenceEntry& e : seq.value()) {
        const bool go_on = e.problem.isOk() ? builder.insertFile(e.path, e.T_W_S)
                                            : builder.bad(e.where, e.problem.message());
        if (!go_on) return kExitBadInput;
      }
      if (!fuseRecords(in, *map)) return kExitBadInput;
    }
  }
  builder.endProgress();
  if (builder.totals().scans == 0) {
    return failUsage("build", "no scan could be inserted (" +
                                  std::to_string(builder.totals().skipped) + " skipped)");
  }
  Totals totals = builder.totals();
  const auto t_refresh = std::chrono::steady_clock::now();
  map->refreshTraversability();
  const double refresh_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_refresh).count();
  totals.seconds_trav += refresh_s;
  totals.seconds_total += refresh_s;
  if (Status saved = map->save(o.out); !saved.isOk()) return failUsage("build", saved.message());
  printSummary(totals, *map, o, builder);
  return kExitOk;
}

}  // namespace octotrav::cli
