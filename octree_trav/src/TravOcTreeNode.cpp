#include "octree_trav/TravOcTreeNode.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace octotrav {

bool TravOcTreeNode::operator==(const TravOcTreeNode& rhs) const {
  const bool sigma_equal =
      (std::isnan(sigma2_) && std::isnan(rhs.sigma2_)) || sigma2_ == rhs.sigma2_;
  return value == rhs.value && z_mean_ == rhs.z_mean_ && n_points_ == rhs.n_points_ &&
         z_run_q_ == rhs.z_run_q_ && t_q_ == rhs.t_q_ && sigma_equal && flags_ == rhs.flags_ &&
         touch_count_ == rhs.touch_count_ && last_touch_s_ == rhs.last_touch_s_;
}

std::istream& TravOcTreeNode::readData(std::istream& s) {
  char buf[kSerializedBytes];
  if (s.read(buf, sizeof(buf))) readFrom(buf);
  return s;
}

std::ostream& TravOcTreeNode::writeData(std::ostream& s) const {
  char buf[kSerializedBytes];
  writeTo(buf);
  return s.write(buf, sizeof(buf));
}

namespace {
template <typename T>
char* put(char* p, const T& v) {
  std::memcpy(p, &v, sizeof(T));
  return p + sizeof(T);
}
template <typename T>
const char* get(const char* p, T& v) {
  std::memcpy(&v, p, sizeof(T));
  return p + sizeof(T);
}
}  // namespace

char* TravOcTreeNode::writeTo(char* p) const {
  p = put(p, value);
  p = put(p, z_mean_);
  p = put(p, n_points_);
  p = put(p, z_run_q_);
  p = put(p, t_q_);
  p = put(p, sigma2_);
  p = put(p, flags_);
  p = put(p, touch_count_);
  return put(p, last_touch_s_);
}

const char* TravOcTreeNode::readFrom(const char* p) {
  p = get(p, value);
  p = get(p, z_mean_);
  p = get(p, n_points_);
  p = get(p, z_run_q_);
  p = get(p, t_q_);
  p = get(p, sigma2_);
  p = get(p, flags_);
  p = get(p, touch_count_);
  return get(p, last_touch_s_);
}

void TravOcTreeNode::addHeightSample(float z) {
  // Running mean; once the count saturates new samples still move it with 1/65535.
  const double n_new = std::min(65535.0, static_cast<double>(n_points_) + 1.0);
  const double run_old = n_points_ > 0 ? static_cast<double>(zRunningMean()) : z;
  const double run_new = run_old + (z - run_old) / n_new;
  n_points_ = static_cast<uint16_t>(n_new);
  const double offset = run_new - static_cast<double>(z_mean_);
  if (n_points_ <= kZFollowPoints || std::abs(offset) > kZCommitTolerance ||
      std::abs(offset) / kZRunUnit > 32767.0) {
    z_mean_ = static_cast<float>(run_new);
    z_run_q_ = 0;
  } else {
    z_run_q_ = static_cast<int16_t>(std::lround(offset / kZRunUnit));
  }
}

void TravOcTreeNode::setHeightStats(float z_mean, uint16_t n) {
  z_mean_ = z_mean;
  n_points_ = n;
  z_run_q_ = 0;
}

void TravOcTreeNode::setScore(float t) {
  if (std::isnan(t)) {
    t_q_ = kNoScore;
    return;
  }
  const float c = std::clamp(t, 0.f, 1.f);
  t_q_ = static_cast<uint16_t>(std::lround(c * 65534.f));
}

void TravOcTreeNode::addTouch(double stamp_s) {
  if (touch_count_ < 255) ++touch_count_;
  flags_ |= kFlagTouched;
  const double s = std::clamp(stamp_s, 0.0, 4294967295.0);
  last_touch_s_ = std::max(last_touch_s_, static_cast<uint32_t>(s));
}

}  // namespace octotrav
