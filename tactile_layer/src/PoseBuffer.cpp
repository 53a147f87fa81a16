#include "tactile_layer/PoseBuffer.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace octotrav::tactile {

std::string PoseBuffer::Config::print() const {
  std::ostringstream s;
  s << "max_interval_s: " << max_interval_s << "\nmax_extrapolation_s: " << max_extrapolation_s
    << "\n";
  return s.str();
}

Status PoseBuffer::add(double stamp_s, const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  std::ostringstream where;
  where << "PoseBuffer::add: base pose at " << stamp_s << " s";
  if (!std::isfinite(stamp_s) || !p.allFinite() || !q.coeffs().allFinite())
    return Status::invalid(where.str() + ": non-finite value");
  if (std::abs(q.norm() - 1.0) > 1e-3)
    return Status::invalid(where.str() + ": quaternion norm " + std::to_string(q.norm()) +
                           " is not 1");
  const auto it = std::lower_bound(stamps_.begin(), stamps_.end(), stamp_s);
  const auto i = static_cast<std::size_t>(it - stamps_.begin());
  if (it != stamps_.end() && *it == stamp_s) {
    positions_[i] = p;
    rotations_[i] = q.normalized();
    return Status::ok();
  }
  stamps_.insert(it, stamp_s);
  positions_.insert(positions_.begin() + static_cast<std::ptrdiff_t>(i), p);
  rotations_.insert(rotations_.begin() + static_cast<std::ptrdiff_t>(i), q.normalized());
  if (stamps_.size() > config_.max_size && config_.max_size > 0) {
    stamps_.erase(stamps_.begin());
    positions_.erase(positions_.begin());
    rotations_.erase(rotations_.begin());
  }
  return Status::ok();
}

Result<Eigen::Isometry3d> PoseBuffer::lookup(double stamp_s) const {
  std::ostringstream where;
  where << "no base pose near " << stamp_s << " s";
  if (stamps_.empty()) return Status::notFound(where.str() + " (no poses recorded)");
  auto pose = [&](std::size_t i) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = rotations_[i].toRotationMatrix();
    T.translation() = positions_[i];
    return T;
  };
  if (stamp_s <= stamps_.front()) {
    if (stamps_.front() - stamp_s <= config_.max_extrapolation_s) return pose(0);
    where << " (first pose at " << stamps_.front() << " s)";
    return Status::notFound(where.str());
  }
  if (stamp_s >= stamps_.back()) {
    if (stamp_s - stamps_.back() <= config_.max_extrapolation_s) return pose(stamps_.size() - 1);
    where << " (last pose at " << stamps_.back() << " s)";
    return Status::notFound(where.str());
  }
  const auto it = std::upper_bound(stamps_.begin(), stamps_.end(), stamp_s);
  const std::size_t i1 = static_cast<std::size_t>(it - stamps_.begin());
  const std::size_t i0 = i1 - 1;
  const double gap = stamps_[i1] - stamps_[i0];
  if (gap > config_.max_interval_s) {
    where << " (the poses around it, at " << stamps_[i0] << " s and " << stamps_[i1]
          << " s, are more than " << config_.max_interval_s << " s apart)";
    return Status::notFound(where.str());
  }
  const double s = (stamp_s - stamps_[i0]) / gap;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rotations_[i0].slerp(s, rotations_[i1]).toRotationMatrix();
  T.translation() = (1.0 - s) * positions_[i0] + s * positions_[i1];
  return T;
}

}  // namespace octotrav::tactile
