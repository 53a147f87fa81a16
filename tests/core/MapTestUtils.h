#pragma once

#include <octomap/octomap.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "octree_trav/TraversabilityMap.h"

namespace octotrav::test {

/// Robot parameters for tests: the defaults at 0.05 m.
inline RobotParams testParams(double res = 0.05) {
  RobotParams p;
  p.resolution_m = res;
  return p;
}

/// Puts LiDAR-like endpoints straight into the map (no ray casting) and refreshes what depends
/// on them: geometry tests control exactly which voxels are occupied.
/// Adds endpoints straight into the tree and refreshes; returns the voxels recomputed.
inline std::size_t addEndpoints(TraversabilityMap& map, const std::vector<octomap::point3d>& pts) {
  TravOcTree& tree = map.mutableTree();
  std::vector<octomap::OcTreeKey> keys;
  for (const auto& p : pts) {
    octomap::OcTreeKey k;
    if (!tree.coordToKeyChecked(p, k)) continue;
    TravOcTreeNode* n = tree.updateNode(k, true);
    n = tree.search(k);
    n->addHeightSample(p.z());
    keys.push_back(k);
  }
  return map.refreshKeys(keys);
}

/// Samples z = f(x, y) on a grid of `step` over [x0, x1] x [y0, y1].
inline std::vector<octomap::point3d> sampleSurface(double x0, double x1, double y0, double y1,
                                                   double step,
                                                   const std::function<double(double, double)>& f) {
  std::vector<octomap::point3d> out;
  for (double y = y0; y <= y1 + 1e-9; y += step)
    for (double x = x0; x <= x1 + 1e-9; x += step)
      out.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(f(x, y)));
  return out;
}

/// A solid box's voxels (all faces) as endpoints, for obstacles: tables, walls, beams.
inline std::vector<octomap::point3d> boxSurface(double x0, double x1, double y0, double y1,
                                                double z0, double z1, double step) {
  std::vector<octomap::point3d> out;
  for (double z = z0; z <= z1 + 1e-9; z += step)
    for (double y = y0; y <= y1 + 1e-9; y += step)
      for (double x = x0; x <= x1 + 1e-9; x += step)
        out.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
  return out;
}

/// LiDAR-like rings of endpoints on a floor at z 0.012 around the origin (radii 0.8 to 4.3 m,
/// 0.7 m apart) and a deck at z 1.212 over x in [1, 3], y in [-1, 1]: measured columns, columns
/// between rings (predicted) and, beyond the outer ring, columns nothing answers.
inline std::vector<octomap::point3d> ringsAndDeck(double res) {
  std::vector<octomap::point3d> pts;
  for (double rr = 0.8; rr < 5.0; rr += 0.7) {
    for (double a = 0; a < 2 * M_PI; a += 0.004) {
      pts.emplace_back(static_cast<float>(rr * std::cos(a)), static_cast<float>(rr * std::sin(a)),
                       0.012f);
    }
  }
  for (const auto& p :
       sampleSurface(1.0, 3.0, -1.0, 1.0, res / 2, [](double, double) { return 1.212; }))
    pts.push_back(p);
  return pts;
}

inline const double kDeg = M_PI / 180.0;

struct Box {
  double x0, x1, y0, y1, z0, z1;
};

// Casts a simple spherical scan from `o` against the ground plane z = 0 and boxes.
inline octomap::Pointcloud castScan(const octomap::point3d& o, const std::vector<Box>& boxes,
                                    std::mt19937& rng, double max_range) {
  octomap::Pointcloud pc;
  std::normal_distribution<double> noise(0.0, 0.01);
  for (int ring = 0; ring < 12; ++ring) {
    const double el = (-25.0 + 2.5 * ring) * M_PI / 180.0;
    for (int az = 0; az < 360; az += 2) {
      const double a = az * M_PI / 180.0;
      const double dx = std::cos(el) * std::cos(a), dy = std::cos(el) * std::sin(a),
                   dz = std::sin(el);
      double best = max_range;
      if (dz < -1e-6) best = std::min(best, -o.z() / dz);
      for (const Box& b : boxes) {
        double t0 = 0, t1 = best;
        const double org[3] = {o.x(), o.y(), o.z()}, dir[3] = {dx, dy, dz};
        const double lo[3] = {b.x0, b.y0, b.z0}, hi[3] = {b.x1, b.y1, b.z1};
        bool hit = true;
        for (int i = 0; i < 3 && hit; ++i) {
          if (std::abs(dir[i]) < 1e-12) {
            hit = org[i] >= lo[i] && org[i] <= hi[i];
            continue;
          }
          double ta = (lo[i] - org[i]) / dir[i], tb = (hi[i] - org[i]) / dir[i];
          if (ta > tb) std::swap(ta, tb);
          t0 = std::max(t0, ta);
          t1 = std::min(t1, tb);
          hit = t0 <= t1;
        }
        if (hit && t0 > 0) best = std::min(best, t0);
      }
      if (best >= max_range) continue;
      const double r = best + noise(rng);
      pc.push_back(static_cast<float>(o.x() + r * dx), static_cast<float>(o.y() + r * dy),
                   static_cast<float>(o.z() + r * dz));
    }
  }
  return pc;
}

}  // namespace octotrav::test
