#pragma once

#include <array>

namespace octotrav::scenarios {

/// The simulated tactile pads of a scene (scene key `tactile`): off unless asked for.
struct TactileSpec {
  bool enabled = false;
  double rate_hz = 10.0;  ///< robot frames a second (every pad samples at each)
  /// Flipper angles fl, fr, bl, br [deg], held along the whole path. 0 is the URDF's zero
  /// (stretched out); the robot config gives none, so 0 is the default.
  std::array<double, 4> flipper_deg = {0.0, 0.0, 0.0, 0.0};
};

}  // namespace octotrav::scenarios
