// Open ground seen by a spinning LiDAR: how much of it does the map answer `traversable`, beside
// a plain 2.5D elevation grid evaluated with the same criteria (equation (1), clearance, the
// same footprint, plane fit and thresholds, no growing support)?
//
//   octotrav_ring_coverage SCAN_FOLDER [RESOLUTION]
//
// SCAN_FOLDER is a scan sequence folder (poses.csv + PCD). "Open ground points" are the points of
// all scans whose 1 m column and its eight neighbours hold nothing 0.3-2.0 m above the column's
// lowest point, whose neighbour columns' lowest points lie within 0.3 m, and which lie within
// 0.1 m of their column's lowest point, 3-30 m from the sensor.
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "octree_trav/PlaneFit.h"
#include "octree_trav/TraversabilityMap.h"

using octotrav::RobotParams;
using octotrav::TraversabilityMap;

namespace {

struct Scan {
  octomap::Pointcloud world;
  octomap::point3d origin;
  octomap::Pointcloud sensor;
  octomap::pose6d pose;
};

bool readScans(const std::string& folder, std::vector<Scan>& scans) {
  std::ifstream f(folder + "/poses.csv");
  if (!f) return false;
  std::string line;
  std::getline(f, line);
  while (std::getline(f, line)) {
    std::stringstream ss(line);
    std::string file, tok;
    std::getline(ss, file, ',');
    std::vector<double> v;
    while (std::getline(ss, tok, ',')) v.push_back(std::stod(tok));
    if (v.size() != 8) return false;
    pcl::PointCloud<pcl::PointXYZ> cloud;
    if (pcl::io::loadPCDFile(folder + "/" + file, cloud) != 0) return false;
    Scan s;
    s.pose = octomap::pose6d(octomath::Vector3(v[1], v[2], v[3]),
                             octomath::Quaternion(v[4], v[5], v[6], v[7]));
    s.origin = s.pose.trans();
    for (const auto& p : cloud.points) {
      if (!std::isfinite(p.x) || (p.x == 0 && p.y == 0 && p.z == 0)) continue;
      s.sensor.push_back(p.x, p.y, p.z);
      s.world.push_back(s.pose.transform(octomap::point3d(p.x, p.y, p.z)));
    }
    scans.push_back(std::move(s));
  }
  return !scans.empty();
}

// The 2.5D baseline: one elevation (highest point) per cell, the footprint neighbourhood.
class ElevationGrid {
 public:
  ElevationGrid(const RobotParams& p, double res) : p_(p), res_(res) {}
  void add(const octomap::point3d& q) {
    const uint64_t k = key(q.x(), q.y());
    auto it = cells_.find(k);
    if (it == cells_.end()) {
      cells_.emplace(k, q.z());
    } else {
      it->second = std::max(it->second, q.z());
    }
  }
  // 0 traversable, 1 non-traversable, 2 unknown.
  int state(double x, double y) const {
    auto self = cells_.find(key(x, y));
    if (self == cells_.end()) return 2;
    const int cx = static_cast<int>(std::floor(x / res_)),
              cy = static_cast<int>(std::floor(y / res_));
    const int R = static_cast<int>(p_.footprint_radius_m / res_);
    octotrav::PlaneFitAccumulator acc;
    double h = 0;
    bool blocked = false;
    int n = 0;
    for (int dx = -R; dx <= R; ++dx)
      for (int dy = -R; dy <= R; ++dy) {
        if (dx * dx + dy * dy > R * R) continue;
        auto it = cells_.find(pack(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        const double dz = it->second - self->second;
        const double d = std::hypot(dx, dy) * res_;
        if (dz > p_.step_critical_m && dz <= p_.clearance_height_m) blocked = true;
        if (std::abs(dz) > p_.neighbour_band_m) continue;
        acc.add(Eigen::Vector3d(dx * res_, dy * res_, dz), 1.0);
        h = std::max(h, std::abs(dz) - d * std::tan(p_.slope_critical_rad));
        ++n;
      }
    octotrav::PlaneFit f;
    if (n < p_.min_support_voxels || !acc.solve(f) || !f.wellConditioned(0.04)) return 2;
    const bool hard = blocked || h >= p_.step_critical_m || f.slope() >= p_.slope_critical_rad ||
                      f.roughness() >= p_.roughness_critical_m;
    const double t = hard ? 1.0
                          : p_.weight_step * h / p_.step_critical_m +
                                p_.weight_slope * f.slope() / p_.slope_critical_rad +
                                p_.weight_roughness * f.roughness() / p_.roughness_critical_m;
    return t < p_.t_threshold ? 0 : 1;
  }

 private:
  static uint64_t pack(int x, int y) {
    return (static_cast<uint64_t>(static_cast<uint32_t>(x)) << 32) | static_cast<uint32_t>(y);
  }
  uint64_t key(double x, double y) const {
    return pack(static_cast<int>(std::floor(x / res_)), static_cast<int>(std::floor(y / res_)));
  }
  RobotParams p_;
  double res_;
  std::unordered_map<uint64_t, float> cells_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SCAN_FOLDER [RESOLUTION]\n", argv[0]);
    return 2;
  }
  RobotParams p;
  p.resolution_m = argc > 2 ? std::atof(argv[2]) : 0.05;
  std::vector<Scan> scans;
  if (!readScans(argv[1], scans)) {
    std::fprintf(stderr, "cannot read the scan sequence folder '%s'\n", argv[1]);
    return 2;
  }
  TraversabilityMap map(p);
  ElevationGrid grid(p, p.resolution_m);
  for (const Scan& s : scans) {
    auto r = map.insertScan(s.sensor, s.pose);
    if (!r) {
      std::fprintf(stderr, "%s\n", r.status().message().c_str());
      return 2;
    }
    for (std::size_t i = 0; i < s.world.size(); ++i) grid.add(s.world[i]);
  }
  // 1 m columns: lowest point and everything in them.
  std::map<std::pair<int, int>, std::vector<float>> col;
  for (const Scan& s : scans)
    for (std::size_t i = 0; i < s.world.size(); ++i) {
      const auto& q = s.world[i];
      col[{static_cast<int>(std::floor(q.x())), static_cast<int>(std::floor(q.y()))}].push_back(
          q.z());
    }
  std::map<std::pair<int, int>, float> zmin;
  for (auto& kv : col) zmin[kv.first] = *std::min_element(kv.second.begin(), kv.second.end());
  auto open = [&](int cx, int cy) {
    const float m = zmin.at({cx, cy});
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) {
        auto c = col.find({cx + dx, cy + dy});
        if (c == col.end()) continue;
        if (std::abs(zmin.at({cx + dx, cy + dy}) - m) > 0.3) return false;
        for (float z : c->second)
          if (z > m + 0.3 && z < m + 2.0) return false;
      }
    return true;
  };
  std::map<int, std::array<int, 3>> by_range;
  int n = 0, ours = 0, flat = 0;
  for (const Scan& s : scans)
    for (std::size_t i = 0; i < s.world.size(); ++i) {
      const auto& q = s.world[i];
      const double r = (q - s.origin).norm();
      if (r < 3 || r > 30) continue;
      const int cx = static_cast<int>(std::floor(q.x())), cy = static_cast<int>(std::floor(q.y()));
      if (q.z() > zmin.at({cx, cy}) + 0.1 || !open(cx, cy)) continue;
      const bool a = map.query(q.x(), q.y(), q.z()).state == octotrav::TravState::kTraversable;
      const bool b = grid.state(q.x(), q.y()) == 0;
      ++n;
      ours += a;
      flat += b;
      auto& br = by_range[static_cast<int>(r / 5) * 5];
      ++br[0];
      br[1] += a;
      br[2] += b;
    }
  if (n == 0) {
    std::printf("no open ground points\n");
    return 1;
  }
  std::printf("resolution %.2f m, %d open ground points\n", p.resolution_m, n);
  std::printf("range_m   points  octotrav_traversable  elevation_grid_traversable\n");
  for (auto& kv : by_range)
    std::printf("%2d-%-2d   %7d  %19.1f%%  %25.1f%%\n", kv.first, kv.first + 5, kv.second[0],
                100.0 * kv.second[1] / kv.second[0], 100.0 * kv.second[2] / kv.second[0]);
  std::printf("all     %7d  %19.1f%%  %25.1f%%\n", n, 100.0 * ours / n, 100.0 * flat / n);

  // Open ground as places, not points: a 0.25 m grid over the open 1 m columns, queried at the
  // column's ground height. Most of these places lie between rings, where no endpoint fell.
  const octomap::point3d o0 = scans.front().origin;
  std::map<int, std::array<int, 3>> places;
  int pn = 0, pours = 0, pflat = 0;
  for (const auto& kv : zmin) {
    if (!open(kv.first.first, kv.first.second)) continue;
    for (double fx = 0.125; fx < 1.0; fx += 0.25)
      for (double fy = 0.125; fy < 1.0; fy += 0.25) {
        const double x = kv.first.first + fx, y = kv.first.second + fy;
        const double r = std::hypot(x - o0.x(), y - o0.y());
        if (r < 3 || r > 30) continue;
        const bool a = map.query(x, y, kv.second + 0.05).state == octotrav::TravState::kTraversable;
        const bool b = grid.state(x, y) == 0;
        ++pn;
        pours += a;
        pflat += b;
        auto& br = places[static_cast<int>(r / 5) * 5];
        ++br[0];
        br[1] += a;
        br[2] += b;
      }
  }
  std::printf("\nopen ground places on a 0.25 m grid: %d\n", pn);
  std::printf("range_m   places  octotrav_traversable  elevation_grid_traversable\n");
  for (auto& kv : places)
    std::printf("%2d-%-2d   %7d  %19.1f%%  %25.1f%%\n", kv.first, kv.first + 5, kv.second[0],
                100.0 * kv.second[1] / kv.second[0], 100.0 * kv.second[2] / kv.second[0]);
  if (pn > 0)
    std::printf("all     %7d  %19.1f%%  %25.1f%%\n", pn, 100.0 * pours / pn, 100.0 * pflat / pn);
  return 0;
}
