#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace octotrav::tactile {

/// A pad's calibrated frame: pressure, force and a saturation flag per contact point, row-major
/// (index r * cols + c), in the pad's layout (PadGeometry).
struct PressureMatrix {
  std::string pad;  ///< pad name ("chassis", "fl_bottom", ...)
  double stamp_s = 0.0;
  int rows = 0;
  int cols = 0;
  std::vector<double> pressure_kpa;
  std::vector<double> force_n;     ///< pressure times the contact point's share of the area
  std::vector<uint8_t> saturated;  ///< 1 where the raw value is at the top of the response

  double at(int r, int c) const { return pressure_kpa[static_cast<std::size_t>(r * cols + c)]; }
  double maxPressure() const;
  double sumForce() const;
};

}  // namespace octotrav::tactile
