#include "tactile_layer/FlipperBuffer.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace octotrav::tactile {

double FlipperBuffer::wrap(double a) {
  const double two_pi = 2.0 * M_PI;
  double w = std::fmod(a, two_pi);
  if (w < 0) w += two_pi;
  if (w >= two_pi) w -= two_pi;
  return w;
}

Status FlipperBuffer::add(double stamp_s, const FlipperAngles& angles) {
  if (!std::isfinite(stamp_s)) return Status::invalid("FlipperBuffer::add: non-finite time stamp");
  FlipperAngles w{};
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (!std::isfinite(angles[i])) {
      std::ostringstream m;
      m << "FlipperBuffer::add: flipper angle " << i << " at " << stamp_s << " s is not finite";
      return Status::invalid(m.str());
    }
    w[i] = wrap(angles[i]);
  }
  const auto it = std::lower_bound(stamps_.begin(), stamps_.end(), stamp_s);
  const auto i = it - stamps_.begin();
  if (it != stamps_.end() && *it == stamp_s) {
    angles_[static_cast<std::size_t>(i)] = w;
    return Status::ok();
  }
  stamps_.insert(it, stamp_s);
  angles_.insert(angles_.begin() + i, w);
  if (stamps_.size() > config_.max_size && config_.max_size > 0) {
    stamps_.erase(stamps_.begin());
    angles_.erase(angles_.begin());
  }
  return Status::ok();
}

Result<FlipperAngles> FlipperBuffer::lookup(double stamp_s) const {
  std::ostringstream where;
  where << "no flipper angles near " << stamp_s << " s";
  if (stamps_.empty()) return Status::notFound(where.str() + " (none recorded)");
  if (stamp_s <= stamps_.front()) {
    if (stamps_.front() - stamp_s <= config_.max_extrapolation_s) return angles_.front();
    return Status::notFound(where.str());
  }
  if (stamp_s >= stamps_.back()) {
    if (stamp_s - stamps_.back() <= config_.max_extrapolation_s) return angles_.back();
    return Status::notFound(where.str());
  }
  const auto it = std::upper_bound(stamps_.begin(), stamps_.end(), stamp_s);
  const std::size_t i1 = static_cast<std::size_t>(it - stamps_.begin());
  const std::size_t i0 = i1 - 1;
  const double gap = stamps_[i1] - stamps_[i0];
  if (gap > config_.max_interval_s) return Status::notFound(where.str());
  const double s = (stamp_s - stamps_[i0]) / gap;
  FlipperAngles out{};
  for (std::size_t k = 0; k < out.size(); ++k) {
    // Shorter arc: a flipper turning through 0/360 deg does not swing the long way round.
    double d = angles_[i1][k] - angles_[i0][k];
    if (d > M_PI) d -= 2.0 * M_PI;
    if (d < -M_PI) d += 2.0 * M_PI;
    out[k] = wrap(angles_[i0][k] + s * d);
  }
  return out;
}

}  // namespace octotrav::tactile
