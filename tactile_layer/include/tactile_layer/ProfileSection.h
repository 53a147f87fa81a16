#pragma once

#include <string>
#include <vector>

#include "tactile_layer/RobotPressure.h"

namespace octotrav::tactile {

/// The pressure profile along one side of the robot (paper Fig. 8), from back to front: at each
/// refined row of the pads on that side, the largest and the mean pressure across the row.
struct SideProfile {
  std::vector<double> x_m;  ///< top-view position along the robot [m]
  std::vector<double> max_kpa;
  std::vector<double> avg_kpa;
  std::vector<std::string> segment;  ///< pad the sample comes from
};

/// Profile sections of the left side (y > 0: the left half of the chassis pad, fl and bl) and
/// the right side (y < 0: right half, fr and br). The chassis pad's centre line (y = 0) belongs
/// to neither.
struct ProfileSection {
  SideProfile left;
  SideProfile right;

  static ProfileSection compute(const RobotPressure& robot);
  /// CSV: `side,segment,x_m,max_kpa,avg_kpa`, one row per sample.
  std::string toCsv() const;
};

}  // namespace octotrav::tactile
