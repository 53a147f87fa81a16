#include "scenarios/Vlp16Config.h"

#include <cmath>
#include <sstream>

namespace octotrav::scenarios {

int Vlp16Config::raysPerRevolution() const {
  return channels * static_cast<int>(std::lround(360.0 / azimuth_step_deg));
}

std::string Vlp16Config::print() const {
  std::ostringstream s;
  s << "channels: " << channels << "\nelevation_min_deg: " << elevation_min_deg
    << "\nelevation_step_deg: " << elevation_step_deg << "\nazimuth_step_deg: " << azimuth_step_deg
    << "\nrate_hz: " << rate_hz << "\nmax_range_m: " << max_range_m
    << "\nrange_noise_m: " << range_noise_m << "\nskew: " << (skew ? "true" : "false")
    << "\nseed: " << seed << "\n";
  return s.str();
}

}  // namespace octotrav::scenarios
