#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "octree_trav/Status.h"
#include "tactile_layer/ProfileSection.h"
#include "tactile_layer/RobotPressure.h"

namespace octotrav::tactile {

/// Where the robot picture puts things: pixel (u, v) of a top-view point, the picture's size and
/// the colour scale's top. The robot's front points up, its left side is on the left.
struct RobotImageLayout {
  int width = 0;
  int height = 0;
  double px_per_m = 0.0;
  double x_max_m = 0.0;  ///< top-view x at the top edge of the drawing area
  double y_max_m = 0.0;  ///< top-view y at the left edge of the drawing area
  int left_px = 0;
  int top_px = 0;
  double scale_max_kpa = 0.0;  ///< pressure drawn in the top colour

  double u(double y_m) const { return left_px + (y_max_m - y_m) * px_per_m; }
  double v(double x_m) const { return top_px + (x_max_m - x_m) * px_per_m; }
};

/// Pressure pictures for the operator (paper Fig. 7 and 8), drawn with cairo and written as PNG
/// atomically (temporary file, then rename).
class PressureRenderer {
 public:
  struct Config {
    double px_per_m = 1000.0;    ///< 1 px per mm
    double scale_max_kpa = 0.0;  ///< top of the colour scale; 0: the frame's maximum, rounded up
  };

  /// The robot's pressure distribution: every pad's refined grid, one square per node, in its
  /// place; pad names; a colour scale with its unit (kPa) and tick labels.
  static Status writeRobotPng(const RobotPressure& robot, const std::string& path,
                              const Config& config);
  /// The profile sections: max and mean pressure along the left and the right side.
  static Status writeProfilePng(const ProfileSection& profile, const std::string& path);

  static RobotImageLayout robotLayout(const RobotPressure& robot, const Config& config);
  /// The colour of a pressure at fraction f of the scale (clamped to 0..1): dark blue, blue,
  /// green, yellow, red.
  static std::array<uint8_t, 3> colour(double f);
  /// The top of the colour scale for a maximum pressure: 1, 2 or 5 times a power of ten.
  static double niceScale(double max_kpa);

  static constexpr int kProfileWidth = 900;
  static constexpr int kProfileHeight = 520;
};

}  // namespace octotrav::tactile
