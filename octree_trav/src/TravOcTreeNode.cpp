#include "octree_trav/TravOcTreeNode.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace octotrav {

static_assert(sizeof(TravOcTreeNode) == 24 && sizeof(TravOcTreeNode) == NodePool::kBlockBytes,
              "TravOcTreeNode is meant to be 24 bytes, a NodePool block");
static_assert(TravOcTreeNode::kStoredFlags == 0x1F &&
                  !(kFlagInferred & TravOcTreeNode::kStoredFlags),
              "a node keeps five flag bits beside its height; an answer's inferred bit is not one");

namespace {

// sigma2's code: the float's bits from 2^-24 up, 12 low mantissa bits dropped (rounded).
constexpr uint32_t kSigmaMinBits = (127u - 24u) << 23;  // 2^-24
constexpr unsigned kSigmaShift = 12;
constexpr uint16_t kSigmaMaxCode = 0xFFFE;

constexpr int32_t kZMaxQ = (1 << 26) - 1;
static_assert(kZMaxQ * TravOcTreeNode::kZUnit >= TravOcTreeNode::kZLimit - TravOcTreeNode::kZUnit,
              "kZLimit is what the height's bits hold");
// Offsets of the running mean from the used height fit an int8 (kZCommitTolerance is 40 units).
constexpr int kZRunMaxQ = 127;
constexpr int kZCommitQ = 40;
static_assert(kZCommitQ <= kZRunMaxQ, "the running offset must fit its byte");
static_assert(kZCommitQ ==
                  static_cast<int>(TravOcTreeNode::kZCommitTolerance / TravOcTreeNode::kZUnit +
                                   0.5),
              "kZCommitQ is kZCommitTolerance in kZUnit");

uint32_t floatBits(float f) {
  uint32_t b;
  std::memcpy(&b, &f, sizeof(b));
  return b;
}

float bitsFloat(uint32_t b) {
  float f;
  std::memcpy(&f, &b, sizeof(f));
  return f;
}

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

uint16_t TravOcTreeNode::quantiseSigma2(float v) {
  if (std::isnan(v)) return kNoSigma2;
  if (!(v > 0.f)) return 0;
  const uint32_t b = floatBits(v);
  // Below the smallest code: 0 or the smallest, whichever is nearer.
  if (b < kSigmaMinBits) return v < 0.5f * bitsFloat(kSigmaMinBits) ? 0 : 1;
  // Within a binade the spacing is linear in the bits: adding half a step rounds to nearest.
  const uint64_t k = (uint64_t{b} - kSigmaMinBits + (1u << (kSigmaShift - 1))) >> kSigmaShift;
  return static_cast<uint16_t>(std::min<uint64_t>(k + 1, kSigmaMaxCode));
}

float TravOcTreeNode::dequantiseSigma2(uint16_t q) {
  if (q == kNoSigma2) return std::numeric_limits<float>::quiet_NaN();
  if (q == 0) return 0.f;
  return bitsFloat(kSigmaMinBits + (static_cast<uint32_t>(q - 1) << kSigmaShift));
}

int32_t TravOcTreeNode::quantiseZ(double z) {
  if (!std::isfinite(z)) return 0;
  const double q = std::round(z / kZUnit);
  return static_cast<int32_t>(std::clamp(q, -double(kZMaxQ), double(kZMaxQ)));
}

bool TravOcTreeNode::operator==(const TravOcTreeNode& rhs) const {
  return value == rhs.value && z_flags_ == rhs.z_flags_ && t_q_ == rhs.t_q_ &&
         sigma2_q_ == rhs.sigma2_q_ && n_points_ == rhs.n_points_ &&
         touch_count_ == rhs.touch_count_ && z_run_q_ == rhs.z_run_q_;
}

std::istream& TravOcTreeNode::readData(std::istream& s) {
  char buf[kSerializedBytes];
  uint32_t last_touch = 0;
  if (s.read(buf, sizeof(buf))) readFrom(buf, last_touch);
  return s;
}

std::ostream& TravOcTreeNode::writeData(std::ostream& s) const {
  char buf[kSerializedBytes];
  writeTo(buf);
  return s.write(buf, sizeof(buf));
}

char* TravOcTreeNode::writeTo(char* p, uint32_t last_touch_s) const {
  p = put(p, value);
  p = put(p, zMean());
  p = put(p, n_points_);
  p = put(p, static_cast<int16_t>(z_run_q_));
  p = put(p, t_q_);
  p = put(p, sigma2());
  p = put(p, flags());
  p = put(p, touch_count_);
  return put(p, last_touch_s);
}

const char* TravOcTreeNode::readFrom(const char* p, uint32_t& last_touch_s) {
  float z = 0.f, s2 = 0.f;
  int16_t z_run = 0;
  uint8_t f = 0;
  p = get(p, value);
  p = get(p, z);
  p = get(p, n_points_);
  p = get(p, z_run);
  p = get(p, t_q_);
  p = get(p, s2);
  p = get(p, f);
  p = get(p, touch_count_);
  p = get(p, last_touch_s);
  z_flags_ = f & kStoredFlags;
  setZQuantized(quantiseZ(z));
  if (std::abs(z_run) <= kZRunMaxQ) {
    z_run_q_ = static_cast<int8_t>(z_run);
  } else {
    // An offset this node cannot hold: commit the running mean.
    setZQuantized(std::clamp(zQuantized() + z_run, -kZMaxQ, kZMaxQ));
    z_run_q_ = 0;
  }
  sigma2_q_ = quantiseSigma2(s2);
  return p;
}

void TravOcTreeNode::addHeightSample(float z, bool from_below) {
  // A voxel that holds a top face keeps the heights of the endpoints seen from above: in a thin
  // slab the underside's endpoints share its voxels, and would pull the top down.
  if (from_below) {
    if (n_points_ > 0 && !isSeenFromBelow()) return;
    setFlags(flags() | kFlagSeenFromBelow);
  } else if (isSeenFromBelow()) {
    clearHeightStats();
  }
  // Running mean; once the count saturates new samples still move it with 1/65535.
  const double n_new = std::min(65535.0, static_cast<double>(n_points_) + 1.0);
  const double run_old =
      n_points_ > 0 ? static_cast<double>(zQuantized() + z_run_q_) * kZUnit : double{z};
  const double run_new = run_old + (z - run_old) / n_new;
  n_points_ = static_cast<uint16_t>(n_new);
  const int32_t run_q = quantiseZ(run_new);
  const int32_t offset = run_q - zQuantized();
  if (n_points_ <= kZFollowPoints || std::abs(offset) > kZCommitQ) {
    setZQuantized(run_q);
    z_run_q_ = 0;
  } else {
    z_run_q_ = static_cast<int8_t>(offset);
  }
}

void TravOcTreeNode::setHeightStats(float z_mean, uint16_t n) {
  setZQuantized(quantiseZ(z_mean));
  n_points_ = n;
  z_run_q_ = 0;
}

uint16_t TravOcTreeNode::quantiseScore(float t) {
  if (std::isnan(t)) return kNoScore;
  const float c = std::clamp(t, 0.f, 1.f);
  return static_cast<uint16_t>(std::lround(c * 65534.f));
}

}  // namespace octotrav
