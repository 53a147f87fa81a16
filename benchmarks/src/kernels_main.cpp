// octotrav_bench_kernels: Google Benchmark kernels of the core on a synthetic site: point
// queries (one by one and in a batch), .ot write and read, load (read + index), a full
// recomputation, the free-space casting of a scan's rays, and the plane fit's eigen solver
// against Eigen's closed form. The site is a SITE x
// SITE m rolling floor (default 50 m) at RES (default 0.05 m), built straight into the tree (no ray
// casting), scored once. Options before Google Benchmark's own:
//   --site-m M  --resolution M
//   --map FILE [--x0 X --y0 Y --size M]  also BM_MapQueries10kBatch: 10,000 points drawn from
//       the square on the ground (z = 0) of a saved map, in one batch, the points and the map
//       the DDS benchmark (octotrav_bench_dds) queries through the server: every prediction
//       made anew (no memo); BM_MapQueries10kBatchRepeated: the same batch asked again on the
//       unchanged map (the predictions from the memo, as the server answers a repeated query)
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "octree_trav/FreeSpaceCaster.h"
#include "octree_trav/SymmetricEigen3.h"
#include "octree_trav/TraversabilityMap.h"
#include "octree_trav/robot/RobotConfig.h"

namespace {

double g_site_m = 50.0;
double g_res = 0.05;

// Google Benchmark prints a kernel's SkipWithError and goes on with exit 0: every failure goes
// through fail(), and main() exits 1 when there was one, so that a caller (ctest, benchmarks/run)
// sees it.
int g_failures = 0;
void fail(benchmark::State& state, const std::string& why) {
  ++g_failures;
  state.SkipWithError(why.c_str());
}

octotrav::RobotParams params() {
  auto robot = octotrav::robot::loadRobotConfig(octotrav::robot::defaultRobotConfigPath());
  octotrav::RobotParams p = robot ? *robot : octotrav::RobotParams{};
  p.resolution_m = g_res;
  return p;
}

double floorHeight(double x, double y) { return 0.3 * std::sin(x / 7.0) * std::cos(y / 9.0); }

// The site, built once per process.
octotrav::TraversabilityMap& site() {
  static std::unique_ptr<octotrav::TraversabilityMap> map = [] {
    auto m = std::make_unique<octotrav::TraversabilityMap>(params());
    octotrav::TravOcTree& tree = m->mutableTree();
    std::vector<octomap::OcTreeKey> keys;
    const double h = 0.5 * g_site_m;
    for (double y = -h; y < h; y += g_res) {
      for (double x = -h; x < h; x += g_res) {
        const double z = floorHeight(x, y);
        octomap::OcTreeKey k;
        if (!tree.coordToKeyChecked(x, y, z, k)) continue;
        tree.updateNode(k, true);
        tree.updateNode(k, true);
        octotrav::TravOcTreeNode* n = tree.search(k);
        n->addHeightSample(static_cast<float>(z));
        n->addHeightSample(static_cast<float>(z));
        keys.push_back(k);
        // Free space above the floor, as a scan leaves it.
        for (int up = 1; up <= 4; ++up) {
          tree.updateNode(octomap::OcTreeKey(k[0], k[1], static_cast<uint16_t>(k[2] + up)), false);
        }
      }
    }
    m->refreshKeys(keys);
    return m;
  }();
  return *map;
}

std::string tempMapPath() {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir ? dir : "/tmp") + "/octotrav_bench_kernels_" + std::to_string(getpid()) +
         ".ot";
}

// n points on the site's floor, the same for every query benchmark.
std::vector<std::array<double, 3>> floorPoints(std::size_t n) {
  std::mt19937 rng(1);
  const double h = 0.5 * g_site_m;
  std::uniform_real_distribution<double> u(-h, h);
  std::vector<std::array<double, 3>> pts(n);
  for (auto& p : pts) {
    p[0] = u(rng);
    p[1] = u(rng);
    p[2] = floorHeight(p[0], p[1]);
  }
  return pts;
}

// A scan's free-space casting alone: 4,096 rays from 0.6 m above the floor to points 2-28 m away
// on it and above it, into a caster begun anew each time (no surfaces: every crossing frees).
void BM_FreeSpaceCast(benchmark::State& state) {
  const double res = g_res;
  octotrav::TravOcTree tree(res);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> r(2.0, 28.0), a(-M_PI, M_PI), z(-0.6, 2.0);
  const octomap::point3d o(0.03f, -0.02f, 0.6f);
  std::vector<octomap::point3d> ends;
  for (int i = 0; i < 4096; ++i) {
    const double d = r(rng), t = a(rng);
    ends.emplace_back(static_cast<float>(d * std::cos(t)), static_cast<float>(d * std::sin(t)),
                      static_cast<float>(z(rng)));
  }
  const octomap::OcTreeKey lo = tree.coordToKey(-29.0, -29.0, -1.0),
                           hi = tree.coordToKey(29.0, 29.0, 3.0);
  octotrav::FreeSpaceCaster caster(res);
  std::size_t crossings = 0;
  for (auto _ : state) {
    caster.begin(lo, hi);
    for (const octomap::point3d& e : ends) caster.cast(o, e);
    crossings += caster.crossings();
  }
  state.counters["crossings_per_s"] =
      benchmark::Counter(static_cast<double>(crossings), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FreeSpaceCast)->Unit(benchmark::kMillisecond);

// 4,096 covariances of floor patches (a thin third axis, rotated at random): what every estimate
// solves.
const std::vector<Eigen::Matrix3d>& patchCovariances() {
  static const std::vector<Eigen::Matrix3d> all = [] {
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::normal_distribution<double> g(0.0, 1.0);
    std::vector<Eigen::Matrix3d> v;
    for (int i = 0; i < 4096; ++i) {
      const double l2 = 0.01 + u(rng), l1 = l2 * (0.05 + 0.95 * u(rng));
      const double l0 = l1 * std::pow(10.0, -1.0 - 5.0 * u(rng));
      const Eigen::Matrix3d r =
          Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
      v.push_back(r * Eigen::Vector3d(l0, l1, l2).asDiagonal() * r.transpose());
    }
    return v;
  }();
  return all;
}

// The plane fit's solver against Eigen's closed form (its baseline), on the same matrices.
void BM_SymmetricEigen3(benchmark::State& state) {
  const auto& m = patchCovariances();
  for (auto _ : state) {
    for (const Eigen::Matrix3d& a : m) benchmark::DoNotOptimize(octotrav::SymmetricEigen3::of(a));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(m.size()));
}
BENCHMARK(BM_SymmetricEigen3);

void BM_EigenComputeDirect(benchmark::State& state) {
  const auto& m = patchCovariances();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  for (auto _ : state) {
    for (const Eigen::Matrix3d& a : m) {
      es.computeDirect(a);
      benchmark::DoNotOptimize(es.eigenvalues());
      benchmark::DoNotOptimize(es.eigenvectors());
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(m.size()));
}
BENCHMARK(BM_EigenComputeDirect);

void BM_PointQueries10k(benchmark::State& state) {
  auto& map = site();
  const std::vector<std::array<double, 3>> pts = floorPoints(10000);
  std::size_t traversable = 0;
  for (auto _ : state) {
    for (const auto& p : pts) {
      traversable += map.query(p[0], p[1], p[2]).state == octotrav::TravState::kTraversable;
    }
  }
  benchmark::DoNotOptimize(traversable);
  state.counters["queries_per_s"] =
      benchmark::Counter(10000.0 * double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PointQueries10k)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same points in one batch (TraversabilityMap::queryPoints), as the server answers a
// QueryPoints request.
void BM_PointQueries10kBatch(benchmark::State& state) {
  auto& map = site();
  const std::vector<std::array<double, 3>> pts = floorPoints(10000);
  std::size_t traversable = 0;
  for (auto _ : state) {
    for (const auto& a : map.queryPoints(pts)) {
      traversable += a.state == octotrav::TravState::kTraversable;
    }
  }
  benchmark::DoNotOptimize(traversable);
  state.counters["queries_per_s"] =
      benchmark::Counter(10000.0 * double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PointQueries10kBatch)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_OtWrite(benchmark::State& state) {
  auto& map = site();
  const std::string path = tempMapPath();
  double bytes = 0;
  for (auto _ : state) {
    auto st = map.save(path);
    if (!st) fail(state, st.message());
    std::ifstream f(path, std::ios::binary | std::ios::ate);
    bytes = double(f.tellg());
  }
  std::remove(path.c_str());
  state.counters["bytes"] = bytes;
  state.counters["MB_per_s"] =
      benchmark::Counter(bytes * double(state.iterations()) / 1e6, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OtWrite)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_OtRead(benchmark::State& state) {
  auto& map = site();
  const std::string path = tempMapPath();
  if (auto st = map.save(path); !st) fail(state, st.message());
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  const double bytes = double(f.tellg());
  for (auto _ : state) {
    auto tree = octotrav::TravOcTree::readFile(path);
    if (!tree) fail(state, tree.status().message());
    benchmark::DoNotOptimize(tree);
  }
  std::remove(path.c_str());
  state.counters["MB_per_s"] =
      benchmark::Counter(bytes * double(state.iterations()) / 1e6, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OtRead)->Unit(benchmark::kMillisecond)->UseRealTime();

// What the server does on --map: read, then rebuild the index (scores are kept as stored).
void BM_MapLoad(benchmark::State& state) {
  auto& map = site();
  const std::string path = tempMapPath();
  if (auto st = map.save(path); !st) fail(state, st.message());
  for (auto _ : state) {
    auto loaded = octotrav::TraversabilityMap::load(path, params());
    if (!loaded) fail(state, loaded.status().message());
    benchmark::DoNotOptimize(loaded);
  }
  std::remove(path.c_str());
  state.counters["surface_voxels"] = double(map.counts().surface_voxels);
}
BENCHMARK(BM_MapLoad)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_FullRecompute(benchmark::State& state) {
  auto& map = site();
  std::size_t n = 0;
  for (auto _ : state) n = map.recomputeAll();
  state.counters["voxels"] = double(n);
}
BENCHMARK(BM_FullRecompute)->Unit(benchmark::kMillisecond)->UseRealTime();

std::string g_map_path;
double g_x0 = -10, g_y0 = -10, g_size = 20;

// The batch the DDS benchmark sends, answered in process: what the server computes of its 10,000
// point round trip. Most points of the square lie between rings or off the map, so most of the
// cost is predictions.
void BM_MapQueries10kBatch(benchmark::State& state, bool memo) {
  static std::unique_ptr<octotrav::TraversabilityMap> map = [] {
    auto loaded = octotrav::TraversabilityMap::load(g_map_path, params());
    return loaded ? std::move(*loaded) : nullptr;
  }();
  if (!map) {
    fail(state, ("cannot load " + g_map_path));
    return;
  }
  // As octotrav_bench_dds draws them (mt19937 seeded 3, x then y).
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, g_size);
  std::vector<std::array<double, 3>> pts(10000);
  for (auto& p : pts) {
    p[0] = g_x0 + u(rng);
    p[1] = g_y0 + u(rng);
    p[2] = 0.0;
  }
  map->setPredictionMemo(memo);
  if (memo) map->queryPoints(pts);  // the first time fills the memo
  std::size_t found = 0, inferred = 0;
  for (auto _ : state) {
    found = inferred = 0;
    for (const auto& a : map->queryPoints(pts)) {
      found += a.found;
      inferred += a.found && (a.flags & octotrav::kFlagInferred);
    }
  }
  state.counters["found"] = double(found);
  state.counters["inferred"] = double(inferred);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> rest = {argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--map" && i + 1 < argc) {
      g_map_path = argv[++i];
    } else if ((a == "--x0" || a == "--y0" || a == "--size") && i + 1 < argc) {
      char* end = nullptr;
      const double v = std::strtod(argv[++i], &end);
      if (end == argv[i] || *end != '\0' || !std::isfinite(v) || (a == "--size" && !(v > 0))) {
        std::fprintf(stderr, "octotrav_bench_kernels: %s needs a number%s\n", a.c_str(),
                     a == "--size" ? " above 0" : "");
        return 2;
      }
      (a == "--x0" ? g_x0 : a == "--y0" ? g_y0 : g_size) = v;
    } else if ((a == "--site-m" || a == "--resolution") && i + 1 < argc) {
      const double v = std::atof(argv[++i]);
      if (!(v > 0)) {
        std::fprintf(stderr, "octotrav_bench_kernels: %s needs a positive number\n", a.c_str());
        return 2;
      }
      (a == "--site-m" ? g_site_m : g_res) = v;
    } else {
      rest.push_back(argv[i]);
    }
  }
  if (!g_map_path.empty()) {
    benchmark::RegisterBenchmark("BM_MapQueries10kBatch", BM_MapQueries10kBatch, false)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark("BM_MapQueries10kBatchRepeated", BM_MapQueries10kBatch, true)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  if (benchmark::ReportUnrecognizedArguments(n, rest.data())) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (g_failures > 0) {
    std::fprintf(stderr, "octotrav_bench_kernels: %d failed kernel run(s)\n", g_failures);
    return 1;
  }
  return 0;
}
