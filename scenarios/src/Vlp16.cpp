#include "scenarios/Vlp16.h"

#include <algorithm>
#include <cmath>

namespace octotrav::scenarios {

namespace {
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
}

Vlp16::Vlp16(const Vlp16Config& config)
    : config_(config), rng_(config.seed), noise_(0.0, 0.5 * config.range_noise_m) {
  const int firings = static_cast<int>(std::lround(360.0 / config_.azimuth_step_deg));
  directions_.reserve(static_cast<std::size_t>(firings) * config_.channels);
  for (int a = 0; a < firings; ++a) {
    const double az = a * config_.azimuth_step_deg * kDegToRad;
    for (int c = 0; c < config_.channels; ++c) {
      const double el = (config_.elevation_min_deg + c * config_.elevation_step_deg) * kDegToRad;
      directions_.emplace_back(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                               std::sin(el));
    }
  }
}

Vlp16Scan Vlp16::scan(const SolidBvh& scene, const PoseAt& pose_at, double stamp_s,
                      const RaySink* sink) {
  Vlp16Scan out;
  out.stamp_s = stamp_s;
  out.T_W_S = pose_at(stamp_s);
  const Eigen::Isometry3d T_S_W = out.T_W_S.inverse();
  const int channels = config_.channels;
  const int firings = static_cast<int>(directions_.size()) / channels;
  const double period = 1.0 / config_.rate_hz;
  const double bound = config_.range_noise_m;
  Eigen::Isometry3d T_W_Sf = out.T_W_S;
  for (int a = 0; a < firings; ++a) {
    if (config_.skew && a > 0) T_W_Sf = pose_at(stamp_s + period * a / firings);
    const Eigen::Matrix3d& R = T_W_Sf.linear();
    const Eigen::Vector3d o = T_W_Sf.translation();
    for (int c = 0; c < channels; ++c) {
      const Eigen::Vector3d& d_S = directions_[static_cast<std::size_t>(a) * channels + c];
      const Eigen::Vector3d d = R * d_S;
      ++out.rays;
      double t;
      if (!scene.castRay(o, d, config_.max_range_m, t)) {
        if (sink) (*sink)(o, d, -1.0);
        continue;
      }
      if (sink) (*sink)(o, d, t);
      const double range = t + std::clamp(noise_(rng_), -bound, bound);
      if (!(range > 0.0)) continue;
      ++out.returns;
      if (config_.skew) {
        const Eigen::Vector3d p = T_S_W * (o + range * d);
        out.points_sensor.push_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                    static_cast<float>(p.z()));
      } else {
        const Eigen::Vector3d p = range * d_S;
        out.points_sensor.push_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                    static_cast<float>(p.z()));
      }
    }
  }
  return out;
}

}  // namespace octotrav::scenarios
