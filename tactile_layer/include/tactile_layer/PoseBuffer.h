#pragma once

#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "octree_trav/Status.h"

namespace octotrav::tactile {

/// The robot's base poses T_W_B over time, looked up at a tactile frame's stamp: interpolated
/// between the two poses around the stamp (position linearly, orientation by slerp) when they
/// are at most max_interval_s apart; the nearest pose when the stamp lies outside the recorded
/// span by at most max_extrapolation_s; refused otherwise.
class PoseBuffer {
 public:
  struct Config {
    double max_interval_s = 1.0;        ///< widest gap between two poses to interpolate across
    double max_extrapolation_s = 0.05;  ///< how far before the first / after the last pose
    std::size_t max_size = 4096;        ///< oldest poses are dropped beyond this (live use)
    std::string print() const;
  };

  PoseBuffer() = default;
  explicit PoseBuffer(Config config) : config_(config) {}

  /// Adds a pose; a stamp seen before replaces its pose; beyond max_size the oldest is dropped.
  /// Refuses a non-finite value or a quaternion whose norm differs from 1 by more than 1e-3 (the
  /// message names the stamp).
  Status add(double stamp_s, const Eigen::Vector3d& p_W_B, const Eigen::Quaterniond& q_W_B);
  Result<Eigen::Isometry3d> lookup(double stamp_s) const;

  std::size_t size() const { return stamps_.size(); }
  bool empty() const { return stamps_.empty(); }

 private:
  Config config_;
  std::vector<double> stamps_;
  std::vector<Eigen::Vector3d> positions_;
  std::vector<Eigen::Quaterniond> rotations_;
};

}  // namespace octotrav::tactile
