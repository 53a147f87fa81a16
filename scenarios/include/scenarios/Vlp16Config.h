#pragma once

#include <cstdint>
#include <string>

namespace octotrav::scenarios {

/// The simulated Velodyne VLP-16: 16 channels from -15 to +15 deg in steps of 2 deg, 0.2 deg
/// azimuth steps at 10 Hz (1,800 firings x 16 = 28,800 rays per revolution), 100 m range.
struct Vlp16Config {
  int channels = 16;
  double elevation_min_deg = -15.0;
  double elevation_step_deg = 2.0;
  double azimuth_step_deg = 0.2;
  double rate_hz = 10.0;        ///< revolutions per second (= scans per second)
  double max_range_m = 100.0;   ///< no return beyond this
  double range_noise_m = 0.03;  ///< +- bound of the range error (Gaussian, sigma = bound / 2)
  bool skew = false;            ///< rays fired along the revolution from the moving robot
  uint32_t seed = 1;            ///< noise generator seed (deterministic runs)

  int raysPerRevolution() const;
  std::string print() const;
};

}  // namespace octotrav::scenarios
