#include "BaselineOctomap.h"

#include <octomap/OcTree.h>

#include <chrono>
#include <cmath>

namespace octotrav::cli {

void BaselineOctomap::addScan(const octomap::Pointcloud& points_sensor,
                              const octomap::pose6d& T_W_S) {
  octomap::Pointcloud kept;
  kept.reserve(points_sensor.size());
  for (std::size_t i = 0; i < points_sensor.size(); ++i) {
    const octomap::point3d& p = points_sensor[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) continue;
    if (p.x() == 0.f && p.y() == 0.f && p.z() == 0.f) continue;
    kept.push_back(p);
  }
  clouds_.push_back(std::move(kept));
  poses_.push_back(T_W_S);
}

BaselineOctomap::Timing BaselineOctomap::run(const RobotParams& params) const {
  octomap::OcTree tree(params.resolution_m);
  tree.setProbHit(params.prob_hit);
  tree.setProbMiss(params.prob_miss);
  tree.setClampingThresMin(params.clamp_min);
  tree.setClampingThresMax(params.clamp_max);
  Timing t;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < clouds_.size(); ++i) {
    tree.insertPointCloud(clouds_[i], octomap::point3d(0, 0, 0), poses_[i], params.max_range_m);
    t.points += clouds_[i].size();
  }
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.scans = clouds_.size();
  t.leaf_nodes = tree.getNumLeafNodes();
  return t;
}

}  // namespace octotrav::cli
