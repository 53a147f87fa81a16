#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <utility>

#include "BaselineOctomap.h"
#include "BuildProgress.h"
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

constexpr const char* kBuildFooter =
    R"(Builds a traversability map from scans and writes it to MAP.ot (atomically).
INPUT is a scan sequence folder (poses.csv + PCD, PLY or KITTI .bin files in the sensor frame),
an OctoMap .graph scan graph, or PCD/PLY/.bin files in the sensor frame placed by --pose (one
--pose for all files, or one per file in order). A .bin file is KITTI's Velodyne format:
float32 x, y, z, remission per point, little endian, no header.

On a terminal a progress line on stderr shows the scan (i/N) and the phase: inserting,
updating traversability, saving; elsewhere (a pipe, a file) nothing but the summary.
The summary (key: value lines) goes to stderr: the result of build is the map file, stdout
stays empty. Exit 0 ok, 2 bad usage or input.)";

struct BuildOptions {
  std::string robot, out;
  std::optional<std::string> resolution, max_range, voxel;  // as given, checked in runBuild()
  bool skip_bad = false, baseline = false;
  std::vector<std::string> poses, inputs;
};

/// The numbers of BuildOptions, checked.
struct BuildNumbers {
  std::optional<double> resolution, max_range;
  double voxel = 0;
};

enum class InputKind { kSequence, kGraph, kCloud };

/// One input, read ahead (poses.csv rows, the graph) so that every scan is counted before the
/// first is inserted.
struct PlannedInput {
  InputKind kind = InputKind::kCloud;
  std::string path;
  octomap::pose6d pose;                       // kCloud
  std::unique_ptr<octomap::ScanGraph> graph;  // kGraph
  std::vector<SequenceEntry> sequence;        // kSequence
  std::size_t scans() const {
    if (kind == InputKind::kGraph) return graph->size();
    return kind == InputKind::kSequence ? sequence.size() : 1;
  }
};

struct Totals {
  std::size_t scans = 0, skipped = 0, points_in = 0, points_used = 0;
  std::size_t nonfinite = 0, no_return = 0, out_of_range = 0, beyond_max_range = 0;
  std::size_t voxel_grid_merged = 0;
  double seconds_insert = 0, seconds_trav = 0, seconds_total = 0;
};

class Builder {
 public:
  Builder(const BuildOptions& o, double voxel, TraversabilityMap& map, BuildProgress& progress)
      : o_(o), voxel_(voxel), map_(map), progress_(progress) {}

  /// The next scan is about to be inserted (or found bad): the progress line shows it.
  void next(const std::string& where) {
    progress_.inserting(++started_, totals_.skipped, where, totals_.points_used);
  }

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
    return true;
  }

  bool insertFile(const std::string& path, const octomap::pose6d& pose) {
    Result<LoadedCloud> cloud = readPointCloud(path, voxel_);
    if (!cloud.isOk()) return bad(path, cloud.status().message());
    totals_.nonfinite += cloud->removed_nonfinite;
    totals_.no_return += cloud->removed_no_return;
    totals_.points_in += cloud->removed_nonfinite + cloud->removed_no_return;
    totals_.voxel_grid_merged += cloud->removed_by_voxel_grid;
    totals_.points_in += cloud->removed_by_voxel_grid;
    return insert(path, cloud->points, pose);
  }

  bool bad(const std::string& where, const std::string& message) {
    progress_.end();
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

  const Totals& totals() const { return totals_; }
  const BaselineOctomap& baseline() const { return baseline_; }

 private:
  const BuildOptions& o_;
  double voxel_;
  TraversabilityMap& map_;
  BuildProgress& progress_;
  Totals totals_;
  BaselineOctomap baseline_;
  std::size_t started_ = 0;
};

// Checks the numbers given; returns an exit code when one is bad.
std::optional<int> checkNumbers(const BuildOptions& o, BuildNumbers& n) {
  const std::pair<const char*, const std::optional<std::string>*> given[] = {
      {"--resolution", &o.resolution}, {"--max-range", &o.max_range}, {"--voxel", &o.voxel}};
  for (const auto& [option, text] : given) {
    if (!*text) continue;
    double d = 0;
    std::string err;
    if (!parsePositiveOption(option, **text, d, err)) return failUsage("build", err);
    if (text == &o.resolution) n.resolution = d;
    if (text == &o.max_range) n.max_range = d;
    if (text == &o.voxel) n.voxel = d;
  }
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

/// Reads every input ahead and checks the poses of loose files; an exit code when one is bad.
std::optional<int> planInputs(const BuildOptions& o, std::vector<PlannedInput>& plan) {
  std::size_t clouds = 0;
  for (const std::string& in : o.inputs) {
    Result<InputKind> k = classify(in);
    if (!k.isOk()) return failUsage("build", k.status().message());
    PlannedInput p;
    p.kind = k.value();
    p.path = in;
    if (p.kind == InputKind::kCloud) ++clouds;
    plan.push_back(std::move(p));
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
  std::size_t cloud_index = 0;
  for (PlannedInput& p : plan) {
    if (p.kind == InputKind::kCloud) {
      p.pose = cloud_poses.size() == 1 ? cloud_poses[0] : cloud_poses[cloud_index];
      ++cloud_index;
    } else if (p.kind == InputKind::kGraph) {
      Result<std::unique_ptr<octomap::ScanGraph>> graph = readScanGraph(p.path);
      if (!graph.isOk()) return failUsage("build", graph.status().message());
      p.graph = std::move(graph.value());
    } else {
      Result<std::vector<SequenceEntry>> seq = readScanSequence(p.path);
      if (!seq.isOk()) return failUsage("build", seq.status().message());
      p.sequence = std::move(seq.value());
    }
  }
  return std::nullopt;
}

/// Inserts every scan of one input; false when the build must stop.
bool insertInput(const PlannedInput& p, Builder& builder, TraversabilityMap& map) {
  if (p.kind == InputKind::kCloud) {
    builder.next(p.path);
    return builder.insertFile(p.path, p.pose);
  }
  if (p.kind == InputKind::kGraph) {
    std::size_t n = 0;
    for (const octomap::ScanNode* node : *p.graph) {
      const std::string where = p.path + " scan " + std::to_string(n++);
      builder.next(where);
      if (!builder.insert(where, *node->scan, node->pose)) return false;
    }
    return true;
  }
  for (const SequenceEntry& e : p.sequence) {
    builder.next(e.problem.isOk() ? e.path : e.where);
    const bool go_on = e.problem.isOk() ? builder.insertFile(e.path, e.T_W_S)
                                        : builder.bad(e.where, e.problem.message());
    if (!go_on) return false;
  }
  return fuseRecords(p.path, map);
}

int runBuild(const BuildOptions& o) {
  BuildNumbers numbers;
  if (std::optional<int> stop = checkNumbers(o, numbers)) return *stop;

  Result<RobotParams> loaded = loadRobotParams(o.robot);
  if (!loaded.isOk()) return failUsage("build", loaded.status().message());
  RobotParams params = loaded.value();
  if (numbers.resolution) params.resolution_m = *numbers.resolution;
  if (numbers.max_range) params.max_range_m = *numbers.max_range;
  if (Status v = params.validate(); !v.isOk()) return failUsage("build", v.message());

  // Every input is classified and read ahead, and the poses of loose files checked, before any
  // work is done.
  std::vector<PlannedInput> plan;
  if (std::optional<int> stop = planInputs(o, plan)) return *stop;
  std::size_t total_scans = 0;
  for (const PlannedInput& p : plan) total_scans += p.scans();

  std::unique_ptr<TraversabilityMap> map;
  try {
    map = std::make_unique<TraversabilityMap>(params);
  } catch (const std::exception& e) {
    return failUsage("build", e.what());
  }
  // Offline, nobody reads the map before the end: one traversability update for all scans.
  map->setRefreshEvery(0);
  BuildProgress progress(total_scans, stderrIsTerminal());
  Builder builder(o, numbers.voxel, *map, progress);
  for (const PlannedInput& p : plan) {
    if (!insertInput(p, builder, *map)) return kExitBadInput;
  }
  if (builder.totals().scans == 0) {
    progress.end();
    return failUsage("build", "no scan could be inserted (" +
                                  std::to_string(builder.totals().skipped) + " skipped)");
  }
  Totals totals = builder.totals();
  progress.updatingTraversability();
  const auto t_refresh = std::chrono::steady_clock::now();
  map->refreshTraversability();
  const double refresh_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_refresh).count();
  totals.seconds_trav += refresh_s;
  totals.seconds_total += refresh_s;
  progress.saving(o.out);
  const Status saved = map->save(o.out);
  progress.end();
  if (!saved.isOk()) return failUsage("build", saved.message());
  printSummary(totals, *map, o, builder);
  return kExitOk;
}

}  // namespace

Subcommand addBuild(CLI::App& program) {
  auto o = std::make_shared<BuildOptions>();
  CLI::App* app = program.add_subcommand("build", "build a traversability map (.ot) from scans");
  app->footer(kBuildFooter);
  addRobotOption(*app, o->robot);
  app->add_option("--resolution", o->resolution, "voxel edge [m] (default: the robot config's)")
      ->type_name("M");
  app->add_option("--max-range", o->max_range,
                  "endpoints farther than M [m] from the sensor only clear space")
      ->type_name("M");
  app->add_option("--voxel", o->voxel, "voxel-grid downsampling of each scan before insertion [m]")
      ->type_name("M");
  app->add_option("--pose", o->poses,
                  "sensor pose of the PCD/PLY/.bin inputs in the map frame (once for all, or "
                  "once per file in order)")
      ->type_name("x,y,z,qw,qx,qy,qz")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->allow_extra_args(false);
  app->add_flag("--skip-bad", o->skip_bad,
                "go on past unreadable scans and bad poses.csv rows, counting them");
  app->add_flag("--baseline-octomap", o->baseline,
                "also time plain octomap::OcTree::insertPointCloud on the same points");
  app->add_option("--out", o->out, "the map written")->type_name("MAP.ot")->required();
  app->add_option("INPUT", o->inputs, "scan sequence folders, .graph files, PCD/PLY/.bin files")
      ->type_name("")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->required();
  return {app, [o] { return runBuild(*o); }};
}

}  // namespace octotrav::cli
