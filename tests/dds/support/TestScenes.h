#pragma once

#include <cmath>
#include <vector>

#include "octotrav_client/ClientTypes.h"

namespace octotrav::test {

/// A sensor 1 m above the origin, looking along the map axes (identity orientation).
inline client::Pose sensorAboveOrigin() {
  client::Pose p;
  p.z = 1.0;
  return p;
}

/// A flat floor at z = 0 over [-half, half]^2 [m], sampled every `spacing` m, as a scan from
/// sensorAboveOrigin() (points in the sensor frame).
inline std::vector<float> flatFloorScan(double half = 2.0, double spacing = 0.025) {
  std::vector<float> xyz;
  const int n = static_cast<int>(std::lround(2 * half / spacing));
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      xyz.push_back(static_cast<float>(-half + i * spacing));
      xyz.push_back(static_cast<float>(-half + j * spacing));
      xyz.push_back(-1.0f);
    }
  }
  return xyz;
}

/// The top of a box standing on the floor: x, y in [x0, x1] x [y0, y1], height h [m], as seen
/// from sensorAboveOrigin().
inline std::vector<float> boxTopScan(double x0, double x1, double y0, double y1, double h,
                                     double spacing = 0.025) {
  std::vector<float> xyz;
  for (double x = x0; x <= x1 + 1e-9; x += spacing) {
    for (double y = y0; y <= y1 + 1e-9; y += spacing) {
      xyz.push_back(static_cast<float>(x));
      xyz.push_back(static_cast<float>(y));
      xyz.push_back(static_cast<float>(h - 1.0));
    }
  }
  return xyz;
}

}  // namespace octotrav::test
