#pragma once

#include <array>
#include <string>
#include <vector>

#include "octree_trav/Status.h"

namespace octotrav::tactile {

/// Flipper angles of fl, fr, bl, br (in flipperNames() order) [rad, 0..2pi].
using FlipperAngles = std::array<double, 4>;

/// Measured flipper angles over time, looked up at a frame's stamp with the same rule as
/// PoseBuffer: between two records at most max_interval_s apart each angle is interpolated on the
/// shorter arc; outside the span the nearest record within max_extrapolation_s; else refused.
class FlipperBuffer {
 public:
  struct Config {
    double max_interval_s = 1.0;
    double max_extrapolation_s = 0.05;
    std::size_t max_size = 4096;  ///< oldest records are dropped beyond this (live use)
  };

  FlipperBuffer() = default;
  explicit FlipperBuffer(Config config) : config_(config) {}

  /// Angles are wrapped into [0, 2pi); beyond max_size the oldest record is dropped. Refuses
  /// non-finite values.
  Status add(double stamp_s, const FlipperAngles& angles_rad);
  Result<FlipperAngles> lookup(double stamp_s) const;
  std::size_t size() const { return stamps_.size(); }

  static double wrap(double angle_rad);

 private:
  Config config_;
  std::vector<double> stamps_;
  std::vector<FlipperAngles> angles_;
};

}  // namespace octotrav::tactile
