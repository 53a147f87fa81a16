#pragma once

#include <string>
#include <vector>

namespace octotrav::tactile {

/// One frame of one tactile module (equations (4)/(5)): the raw values of its rows x cols contact
/// points, row-major (index r * cols + c), as the module's radio sent them.
struct ModuleFrame {
  std::string module_id;  ///< MAC address of the module's radio
  double stamp_s = 0.0;   ///< time the module sampled the pad [s]
  int rows = 0;
  int cols = 0;
  std::vector<double> raw;  ///< raw sensor units
};

/// The combined robot frame (equation (6)): the frames of the modules that reported, each with
/// its own time stamp.
struct RobotFrame {
  std::vector<ModuleFrame> modules;
};

}  // namespace octotrav::tactile
