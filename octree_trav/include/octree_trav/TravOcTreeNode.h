#pragma once

#include <octomap/OcTreeNode.h>

#include <cmath>
#include <cstdint>
#include <istream>
#include <limits>
#include <ostream>

namespace octotrav {

/// Voxel flags. kTouched is public (the wire's and the CLI's `touched`); the others describe how
/// a voxel came to be.
enum VoxelFlag : uint8_t {
  kFlagTouched = 0x01,   ///< a tactile contact above threshold verified this voxel
  kFlagSurface = 0x02,   ///< occupied with the voxel above not occupied (cached by the estimator)
  kFlagFilled = 0x04,    ///< created by tactile fill where the LiDAR never saw the ground
  kFlagInferred = 0x08,  ///< answers only: predicted for a column with no voxel (between rings)
};

/// An OctoMap occupancy node that also carries the sub-voxel height of the LiDAR endpoints,
/// the traversability score t in [0, 1] (quantised to 1/65534), its variance sigma2, and flags
/// with a touch count and the last touch time. 20 bytes beyond OcTreeNode's, 32 in all.
///
/// Field meaning is documented in octree_trav/README.md; the .ot layout of one node is
/// log-odds(f32) z(f32) n(u16) z_run(i16) t(u16) sigma2(f32) flags(u8) touches(u8)
/// last_touch(u32), host byte order like OctoMap's own float.
class TravOcTreeNode : public octomap::OcTreeNode {
 public:
  static constexpr uint16_t kNoScore = 0xFFFF;
  static constexpr float kZRunUnit = 1e-4f;  ///< quantum of the running mean's offset [m]
  /// The height the geometry uses follows the running mean of the endpoints while the voxel
  /// has few of them, then only when the mean has moved more than this [m]: a well-measured
  /// voxel re-measured by every scan stays the same to the estimator (no recomputation), and
  /// what it uses is never farther than this from the mean.
  static constexpr float kZCommitTolerance = 0.004f;
  static constexpr uint16_t kZFollowPoints = 3;

  TravOcTreeNode() = default;

  /// Copies the payload, not the children (OctoMap calls it when expanding and pruning).
  void copyData(const TravOcTreeNode& from) {
    octomap::OcTreeNode::copyData(from);
    z_mean_ = from.z_mean_;
    n_points_ = from.n_points_;
    z_run_q_ = from.z_run_q_;
    t_q_ = from.t_q_;
    sigma2_ = from.sigma2_;
    flags_ = from.flags_;
    touch_count_ = from.touch_count_;
    last_touch_s_ = from.last_touch_s_;
  }

  /// Every field equal (NaN sigma2 equals NaN): used by tests and the round trip, not by pruning.
  bool operator==(const TravOcTreeNode& rhs) const;
  bool operator!=(const TravOcTreeNode& rhs) const { return !(*this == rhs); }

  std::istream& readData(std::istream& s);
  std::ostream& writeData(std::ostream& s) const;
  /// The same bytes as writeData, into memory; returns the end of what was written.
  char* writeTo(char* out) const;
  /// The same as readData, from memory (kSerializedBytes readable).
  const char* readFrom(const char* in);
  static constexpr std::size_t kSerializedBytes = 4 + 4 + 2 + 2 + 2 + 4 + 1 + 1 + 4;

  // --- height statistics --------------------------------------------------------------------
  /// Number of LiDAR endpoints that fell in this voxel (saturates at 65535).
  uint16_t pointCount() const { return n_points_; }
  /// The endpoint height the geometry uses [m, map frame] (see kZCommitTolerance); meaningful
  /// when pointCount() > 0 or the voxel is filled.
  float zMean() const { return z_mean_; }
  /// The running mean of every endpoint height [m] (to kZRunUnit).
  float zRunningMean() const { return z_mean_ + static_cast<float>(z_run_q_) * kZRunUnit; }
  bool hasHeight() const { return n_points_ > 0 || (flags_ & kFlagFilled); }
  /// Adds one endpoint height z [m] to the running mean (and maybe to the height used).
  void addHeightSample(float z);
  /// Sets the height statistics directly (tactile fill, tests).
  void setHeightStats(float z_mean, uint16_t n);
  void clearHeightStats() {
    z_mean_ = 0.f;
    n_points_ = 0;
    z_run_q_ = 0;
  }

  // --- traversability -----------------------------------------------------------------------
  /// Score t in [0, 1], NaN when the voxel is not a scored surface voxel.
  float score() const {
    return t_q_ == kNoScore ? std::numeric_limits<float>::quiet_NaN()
                            : static_cast<float>(t_q_) / 65534.f;
  }
  uint16_t scoreQuantized() const { return t_q_; }
  void setScore(float t);
  /// Variance of t; NaN when not a surface voxel.
  float sigma2() const { return sigma2_; }
  void setSigma2(float v) { sigma2_ = v; }
  void clearTraversability() {
    t_q_ = kNoScore;
    sigma2_ = std::numeric_limits<float>::quiet_NaN();
    flags_ = static_cast<uint8_t>(flags_ & ~kFlagSurface);
  }

  // --- flags and touches --------------------------------------------------------------------
  uint8_t flags() const { return flags_; }
  void setFlags(uint8_t f) { flags_ = f; }
  bool isTouched() const { return flags_ & kFlagTouched; }
  bool isSurfaceFlag() const { return flags_ & kFlagSurface; }
  uint8_t touchCount() const { return touch_count_; }
  /// Last touch time [s since the epoch of the stamps, whole seconds].
  uint32_t lastTouchSeconds() const { return last_touch_s_; }
  /// Marks one touch at stamp_s (count saturates at 255).
  void addTouch(double stamp_s);
  void setTouchState(uint8_t count, uint32_t last_s) {
    touch_count_ = count;
    last_touch_s_ = last_s;
    if (count > 0) flags_ |= kFlagTouched;
  }

  /// True when the node carries nothing but occupancy: the only nodes the pruning rule merges.
  bool hasPayload() const {
    return n_points_ != 0 || t_q_ != kNoScore || flags_ != 0 || touch_count_ != 0;
  }

 private:
  // Ordered so that the members fill OcTreeNode's tail padding: 32 bytes in all.
  float z_mean_ = 0.f;
  float sigma2_ = std::numeric_limits<float>::quiet_NaN();
  uint32_t last_touch_s_ = 0;
  uint16_t n_points_ = 0;
  int16_t z_run_q_ = 0;  // running mean - z_mean_, in kZRunUnit
  uint16_t t_q_ = kNoScore;
  uint8_t flags_ = 0;
  uint8_t touch_count_ = 0;
};

}  // namespace octotrav
