#pragma once

#include "server/service/MapServiceTypes.h"

namespace octotrav::server::test {

/// A scan of the floor patch x in [x0, x0 + length], |y| <= half_width at z = 0, seen from 1 m
/// above the origin, one point every `step`.
inline ScanIn floorPatch(double x0, double stamp_s, double length = 1.0, double half_width = 1.0,
                         double step = 0.025) {
  ScanIn scan;
  scan.stamp_s = stamp_s;
  scan.sensor_pose.z = 1.0;
  for (double x = x0; x <= x0 + length + 1e-9; x += step) {
    for (double y = -half_width; y <= half_width + 1e-9; y += step) {
      scan.xyz.insert(scan.xyz.end(), {static_cast<float>(x), static_cast<float>(y), -1.0f});
    }
  }
  return scan;
}

}  // namespace octotrav::server::test
