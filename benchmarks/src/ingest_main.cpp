// octotrav_bench_ingest: one engine ingesting one scan sequence, as a process of its own, so
// that benchmarks/run can compare whole processes side by side on the same scans. Prints one
// JSON object on stdout.
#include <octomap/OcTree.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ScanFile.h"
#include "SimulatedScans.h"
#include "octree_trav/TraversabilityMap.h"
#include "octree_trav/robot/RobotConfig.h"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

const char* kUsage =
    "usage: octotrav_bench_ingest --engine ours|exact|octomap [--resolution M] [--max-range M]\n"
    "                             (--scans FILE | --scene NAME [--speed V]) [--max-scans N]\n"
    "                             [--robot CONFIG] [--threads N] [--refresh-every N]\n"
    "                             [--full-recompute] [--no-fold]\n"
    "                             [--io DIR] [--save MAP.ot] [--map MAP.ot] [--first-scan N]\n"
    "                             [--per-scan CSV]\n"
    "  ours     TraversabilityMap::insertScan (fast insertion + incremental update)\n"
    "  exact    the same with exact per-ray casting\n"
    "  octomap  plain octomap::OcTree::insertPointCloud, as octomap_server does per scan\n"
    "  --refresh-every N  the traversability update once every N scans (1: each scan)\n"
    "  --no-fold          estimate every dependent voxel anew (no footprints kept)\n"
    "  --map MAP.ot       start from a saved map (ours, exact; its resolution)\n"
    "  --first-scan N     skip the first N scans of --scans (resume where --save stopped)\n";

int usage(const std::string& why) {
  std::cerr << "octotrav_bench_ingest: " << why << "\n" << kUsage;
  return 2;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t i =
      std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(p * v.size())) - 1);
  return v[i];
}
// Median of the k-th tenth (0-based) of the per-scan times.
double tenthMedian(const std::vector<double>& v, int k) {
  const std::size_t n = v.size(), a = n * k / 10, b = n * (k + 1) / 10;
  if (b <= a) return std::nan("");
  return median(std::vector<double>(v.begin() + long(a), v.begin() + long(b)));
}
std::size_t peakRssBytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<std::size_t>(u.ru_maxrss) * 1024;
}
std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char b[64];
  std::snprintf(b, sizeof(b), "%.6g", v);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  std::string engine, scans_file, scene, io_dir, per_scan_csv, robot_file, save_to, start_map;
  std::size_t first_scan = 0;
  double resolution = 0, max_range = 0, speed = 0;
  int max_scans = 0, threads = 2, refresh_every = 1;
  bool full_recompute = false, fold = true;
  std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= args.size()) return false;
      out = args[++i];
      return true;
    };
    std::string v;
    try {
      if (a == "--help" || a == "-h") {
        std::cout << kUsage;
        return 0;
      } else if (a == "--engine" && value(engine)) {
      } else if (a == "--scans" && value(scans_file)) {
      } else if (a == "--scene" && value(scene)) {
      } else if (a == "--io" && value(io_dir)) {
      } else if (a == "--robot" && value(robot_file)) {
      } else if (a == "--save" && value(save_to)) {
      } else if (a == "--map" && value(start_map)) {
      } else if (a == "--first-scan" && value(v)) {
        first_scan = static_cast<std::size_t>(std::stoul(v));
      } else if (a == "--per-scan" && value(per_scan_csv)) {
      } else if (a == "--resolution" && value(v)) {
        resolution = std::stod(v);
      } else if (a == "--max-range" && value(v)) {
        max_range = std::stod(v);
      } else if (a == "--speed" && value(v)) {
        speed = std::stod(v);
      } else if (a == "--refresh-every" && value(v)) {
        refresh_every = std::stoi(v);
      } else if (a == "--threads" && value(v)) {
        threads = std::stoi(v);
      } else if (a == "--max-scans" && value(v)) {
        max_scans = std::stoi(v);
      } else if (a == "--full-recompute") {
        full_recompute = true;
      } else if (a == "--no-fold") {
        fold = false;
      } else {
        return usage("bad or incomplete option '" + a + "'");
      }
    } catch (const std::exception&) {
      return usage("'" + v + "' is not a number (" + a + ")");
    }
  }
  if (engine != "ours" && engine != "exact" && engine != "octomap")
    return usage("--engine must be ours, exact or octomap");
  if (scans_file.empty() == scene.empty()) return usage("give one of --scans and --scene");
  if (!start_map.empty() && engine == "octomap") return usage("--map is for ours and exact");
  if (first_scan > 0 && scans_file.empty()) return usage("--first-scan is for --scans");

  if (robot_file.empty()) robot_file = octotrav::robot::defaultRobotConfigPath();
  auto robot = octotrav::robot::loadRobotConfig(robot_file);
  if (!robot) {
    std::cerr << "octotrav_bench_ingest: " << robot.status().message() << "\n";
    return 2;
  }
  octotrav::RobotParams params = *robot;

  // The input: a recorded file (mapped before the clock starts, each scan copied out off the
  // clock) or scans simulated one at a time (simulation time is left out of every figure).
  std::optional<octotrav::bench::ScanFileReader> recorded;
  std::unique_ptr<octotrav::bench::SimulatedScans> sim;
  if (!scans_file.empty()) {
    auto r = octotrav::bench::ScanFileReader::open(scans_file);
    if (!r) {
      std::cerr << "octotrav_bench_ingest: " << r.status().message() << "\n";
      return 2;
    }
    recorded = std::move(r.value());
    if (first_scan >= recorded->size()) {
      return usage("--first-scan " + std::to_string(first_scan) + ": '" + scans_file + "' holds " +
                   std::to_string(recorded->size()) + " scans");
    }
  } else {
    auto s = octotrav::bench::SimulatedScans::open(scene, params, {max_scans, speed});
    if (!s) {
      std::cerr << "octotrav_bench_ingest: " << s.status().message() << "\n";
      return 2;
    }
    sim = std::move(s.value());
    if (sim->sceneResolution() > 0) params.resolution_m = sim->sceneResolution();
    if (sim->sceneMaxRange() > 0) params.max_range_m = sim->sceneMaxRange();
  }
  if (resolution > 0) params.resolution_m = resolution;
  if (max_range > 0) params.max_range_m = max_range;
  if (auto st = params.validate(); !st) return usage(st.message());

  std::unique_ptr<octotrav::TraversabilityMap> map;
  std::unique_ptr<octomap::OcTree> octree;
  if (engine == "octomap") {
    octree = std::make_unique<octomap::OcTree>(params.resolution_m);
    octree->setProbHit(params.prob_hit);
    octree->setProbMiss(params.prob_miss);
    octree->setClampingThresMin(params.clamp_min);
    octree->setClampingThresMax(params.clamp_max);
  } else {
    if (start_map.empty()) {
      map = std::make_unique<octotrav::TraversabilityMap>(params);
    } else {
      auto loaded = octotrav::TraversabilityMap::load(start_map, params);
      if (!loaded) {
        std::cerr << "octotrav_bench_ingest: " << loaded.status().message() << "\n";
        return 2;
      }
      map = std::move(loaded.value());
      params.resolution_m = map->resolution();
    }
    map->setInsertionMode(engine == "exact" ? octotrav::InsertionMode::kExact
                                            : octotrav::InsertionMode::kFast);
    map->setThreads(static_cast<unsigned>(std::max(1, threads)));
    map->setRefreshEvery(static_cast<unsigned>(std::max(0, refresh_every)));
    map->setFoldChanges(fold);
  }

  std::vector<double> scan_s, trav_s, insert_s;
  std::vector<double> points_n, changed_n, recomputed_n;  // per scan, for --per-scan
  double changed_sum = 0, recomputed_sum = 0, footprint_sum = 0, grown_sum = 0, folded_sum = 0,
         folded_grown_sum = 0, freed_sum = 0, left_out_sum = 0;
  std::size_t fold_bytes_max = 0;
  std::size_t points = 0;
  std::size_t index = first_scan;
  const std::size_t end_index = !recorded ? 0
                                : max_scans > 0
                                    ? std::min(recorded->size(), index + std::size_t(max_scans))
                                    : recorded->size();
  octotrav::bench::RecordedScan scan;
  const auto t_all = Clock::now();
  for (;;) {
    const octotrav::bench::RecordedScan* s = nullptr;
    if (sim) {
      if (!sim->next(scan)) break;
      s = &scan;
    } else {
      if (index >= end_index) break;
      recorded->read(index++, scan);  // off the clock, as a simulated scan's making
      s = &scan;
    }
    points += s->points_sensor.size();
    const auto t0 = Clock::now();
    if (octree) {
      octree->insertPointCloud(s->points_sensor, octomap::point3d(0, 0, 0), s->T_W_S,
                               params.max_range_m);
      scan_s.push_back(since(t0));
    } else {
      auto r = map->insertScan(s->points_sensor, s->T_W_S);
      scan_s.push_back(since(t0));
      if (!r) {
        std::cerr << "octotrav_bench_ingest: scan " << scan_s.size() << ": " << r.status().message()
                  << "\n";
        return 2;
      }
      trav_s.push_back(r->seconds_traversability);
      insert_s.push_back(r->seconds_insert);
      changed_sum += double(r->voxels_changed - r->voxels_unchanged);
      recomputed_sum += double(r->voxels_recomputed);
      footprint_sum += double(r->recomputed_footprint);
      grown_sum += double(r->recomputed_grown);
      freed_sum += double(r->voxels_freed);
      left_out_sum += double(r->misses_left_out);
      if (r->traversability_updated) {
        folded_sum += double(map->foldStats().folded);
        folded_grown_sum += double(map->foldStats().folded_grown);
      }
      fold_bytes_max = std::max(fold_bytes_max, map->foldStats().bytes);
      points_n.push_back(double(s->points_sensor.size()));
      changed_n.push_back(double(r->voxels_changed - r->voxels_unchanged));
      recomputed_n.push_back(double(r->voxels_recomputed));
    }
  }
  if (map && map->traversabilityPending()) {
    // The scans after the last update: folded in on the clock, as the last scan's.
    const auto t0 = Clock::now();
    recomputed_sum += double(map->refreshTraversability());
    footprint_sum += double(map->lastRecomputedFootprint());
    grown_sum += double(map->lastRecomputedGrown());
    folded_sum += double(map->foldStats().folded);
    folded_grown_sum += double(map->foldStats().folded_grown);
    const double w = since(t0);
    scan_s.back() += w;
    trav_s.back() += w;
  }
  const double wall_ingest = since(t_all);
  double total = 0, trav = 0;
  for (double v : scan_s) total += v;
  for (double v : trav_s) trav += v;
  double insert = 0;
  for (double v : insert_s) insert += v;

  std::string out = "{\"engine\":\"" + engine + "\",\"resolution\":" + num(params.resolution_m) +
                    ",\"max_range\":" + num(params.max_range_m) +
                    ",\"scans\":" + std::to_string(scan_s.size()) +
                    ",\"points\":" + std::to_string(points) + ",\"seconds\":" + num(total) +
                    ",\"wall_ingest_s\":" + num(wall_ingest) +
                    ",\"points_per_s\":" + num(total > 0 ? points / total : 0) +
                    ",\"scan_ms_p50\":" + num(1e3 * median(scan_s)) +
                    ",\"scan_ms_p95\":" + num(1e3 * percentile(scan_s, 0.95)) +
                    ",\"tenth2_median_ms\":" + num(1e3 * tenthMedian(scan_s, 1)) +
                    ",\"tenth10_median_ms\":" + num(1e3 * tenthMedian(scan_s, 9));
  if (map) {
    out += ",\"refresh_every\":" + std::to_string(refresh_every) +
           ",\"trav_share\":" + num(total > 0 ? trav / total : 0) +
           ",\"trav_ms_p50\":" + num(1e3 * median(trav_s)) + ",\"insert_s\":" + num(insert) +
           ",\"insert_ms_p50\":" + num(1e3 * median(insert_s)) +
           ",\"changed_per_scan\":" + num(changed_sum / double(scan_s.size())) +
           ",\"recomputed_per_scan\":" + num(recomputed_sum / double(scan_s.size())) +
           ",\"recomputed_footprint_per_scan\":" + num(footprint_sum / double(scan_s.size())) +
           ",\"recomputed_grown_per_scan\":" + num(grown_sum / double(scan_s.size())) +
           ",\"folded_per_scan\":" + num(folded_sum / double(scan_s.size())) +
           ",\"folded_grown_per_scan\":" + num(folded_grown_sum / double(scan_s.size())) +
           ",\"freed_per_scan\":" + num(freed_sum / double(scan_s.size())) +
           ",\"misses_left_out_per_scan\":" + num(left_out_sum / double(scan_s.size())) +
           ",\"footprints_kept_bytes_max\":" + std::to_string(fold_bytes_max);
    const auto c = map->counts();
    out += ",\"memory_bytes\":" + std::to_string(c.memory_bytes) +
           ",\"leaf_nodes\":" + std::to_string(c.leaf_nodes) +
           ",\"surface_voxels\":" + std::to_string(c.surface_voxels);
    if (full_recompute) {
      const auto t0 = Clock::now();
      const std::size_t n = map->recomputeAll();
      out += ",\"full_recompute_s\":" + num(since(t0)) +
             ",\"full_recompute_voxels\":" + std::to_string(n);
    }
    if (!io_dir.empty()) {
      const std::string path = io_dir + "/octotrav_bench_" + engine + ".ot";
      const auto t0 = Clock::now();
      auto st = map->save(path);
      const double w = since(t0);
      if (!st) {
        std::cerr << "octotrav_bench_ingest: " << st.message() << "\n";
        return 2;
      }
      std::ifstream sz(path, std::ios::binary | std::ios::ate);
      const double bytes = static_cast<double>(sz.tellg());
      const auto t1 = Clock::now();
      auto back = octotrav::TravOcTree::readFile(path);
      const double r = since(t1);
      const auto t2 = Clock::now();
      auto loaded = octotrav::TraversabilityMap::load(path, params);
      const double l = since(t2);
      if (!back || !loaded) {
        std::cerr << "octotrav_bench_ingest: reading the map back failed\n";
        return 2;
      }
      std::remove(path.c_str());
      out += ",\"file_bytes\":" + num(bytes) + ",\"write_mb_s\":" + num(bytes / 1e6 / w) +
             ",\"read_mb_s\":" + num(bytes / 1e6 / r) + ",\"load_s\":" + num(l);
    }
  } else {
    out += ",\"memory_bytes\":" + std::to_string(octree->memoryUsage()) +
           ",\"leaf_nodes\":" + std::to_string(octree->getNumLeafNodes());
  }
  if (map && !save_to.empty()) {
    if (auto st = map->save(save_to); !st) {
      std::cerr << "octotrav_bench_ingest: " << st.message() << "\n";
      return 2;
    }
  }
  out += ",\"peak_rss_bytes\":" + std::to_string(peakRssBytes()) + "}";
  std::cout << out << std::endl;

  if (!per_scan_csv.empty()) {
    std::ofstream f(per_scan_csv);
    f << "scan,seconds,seconds_traversability,seconds_insert,points,voxels_changed,"
         "voxels_recomputed\n";
    const auto at = [](const std::vector<double>& v, std::size_t i) {
      return i < v.size() ? v[i] : 0.0;
    };
    for (std::size_t i = 0; i < scan_s.size(); ++i) {
      f << i << "," << scan_s[i] << "," << at(trav_s, i) << "," << at(insert_s, i) << ","
        << at(points_n, i) << "," << at(changed_n, i) << "," << at(recomputed_n, i) << "\n";
    }
  }
  return 0;
}
