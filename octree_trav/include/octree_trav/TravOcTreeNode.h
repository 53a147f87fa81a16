#pragma once

#include <octomap/OcTreeNode.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <istream>
#include <limits>
#include <ostream>

#include "octree_trav/NodePool.h"
#include "octree_trav/VoxelFlags.h"

namespace octotrav {

/// An OctoMap occupancy node that also carries the height of the LiDAR endpoints, the
/// traversability score t in [0, 1], its variance sigma2, flags and a touch count, quantised into
/// 12 bytes that fill OcTreeNode's tail padding and one more word: 24 bytes in all (OcTreeNode
/// is 16). The last touch time, rare, lives in TravOcTree's side table.
///
/// Quanta (docs/traversability.md, "The tree and its node"): heights to kZUnit (0.1 mm) within
/// +-kZLimit; t to 1/65534; sigma2 to a relative 2^-12 over [2^-24, 256) (0 below, saturating
/// above, NaN kept).
///
/// The .ot layout of one node is log-odds(f32) z(f32) n(u16) z_run(i16) t(u16) sigma2(f32)
/// flags(u8) touches(u8) last_touch(u32), host byte order like OctoMap's own float.
class TravOcTreeNode : public octomap::OcTreeNode {
 public:
  static constexpr uint16_t kNoScore = 0xFFFF;
  /// Quantum of the stored heights, the used one and the running mean's offset [m].
  static constexpr double kZUnit = 1e-4;
  /// Heights are kept within +-kZLimit [m] (27 signed bits of kZUnit).
  static constexpr double kZLimit = 6710.8863;
  /// The height the geometry uses follows the running mean of the endpoints while the voxel
  /// has few of them, then only when the mean has moved more than this [m]: a well-measured
  /// voxel re-measured by every scan stays the same to the estimator (no recomputation), and
  /// what it uses is never farther than this from the mean.
  static constexpr float kZCommitTolerance = 0.004f;
  static constexpr uint16_t kZFollowPoints = 3;
  /// The flags a node keeps (the five stored VoxelFlag bits; never kFlagInferred).
  static constexpr uint8_t kStoredFlags =
      kFlagTouched | kFlagSurface | kFlagFilled | kFlagLocalSupport | kFlagSeenFromBelow;

  TravOcTreeNode() = default;

  /// Nodes come from NodePool (OctoMap news and deletes them one by one).
  static void* operator new(std::size_t n) {
    return n == NodePool::kBlockBytes ? NodePool::allocate() : ::operator new(n);
  }
  static void operator delete(void* p, std::size_t n) noexcept {
    if (n == NodePool::kBlockBytes) {
      NodePool::release(p);
    } else {
      ::operator delete(p);
    }
  }

  /// Copies the payload, not the children (OctoMap calls it when expanding and pruning).
  void copyData(const TravOcTreeNode& from) {
    octomap::OcTreeNode::copyData(from);
    z_flags_ = from.z_flags_;
    t_q_ = from.t_q_;
    sigma2_q_ = from.sigma2_q_;
    n_points_ = from.n_points_;
    touch_count_ = from.touch_count_;
    z_run_q_ = from.z_run_q_;
  }

  /// Every field equal: used by tests and the round trip, not by pruning.
  bool operator==(const TravOcTreeNode& rhs) const;
  bool operator!=(const TravOcTreeNode& rhs) const { return !(*this == rhs); }

  /// The array of the children's pointers (nullptr without children): what a search reads
  /// next, for a prefetch (searchTreeBatch).
  const void* childrenArray() const { return children; }

  /// The node's bytes of a .ot file; the stream forms, which OctoMap's generic code calls, write
  /// a last touch of 0 and drop the one read (TravOcTree's reader and writer carry it).
  std::istream& readData(std::istream& s);
  std::ostream& writeData(std::ostream& s) const;
  /// The same bytes as writeData with the given last touch, into memory; returns the end.
  char* writeTo(char* out, uint32_t last_touch_s = 0) const;
  /// The same as readData, from memory (kSerializedBytes readable); the last touch read is
  /// returned through `last_touch_s`.
  const char* readFrom(const char* in, uint32_t& last_touch_s);
  static constexpr std::size_t kSerializedBytes = 4 + 4 + 2 + 2 + 2 + 4 + 1 + 1 + 4;

  // --- height statistics --------------------------------------------------------------------
  /// Number of LiDAR endpoints that fell in this voxel (saturates at 65535).
  uint16_t pointCount() const { return n_points_; }
  /// The endpoint height the geometry uses [m, map frame, to kZUnit] (see kZCommitTolerance);
  /// meaningful when pointCount() > 0 or the voxel is filled.
  float zMean() const { return static_cast<float>(static_cast<double>(zQuantized()) * kZUnit); }
  /// The running mean of every endpoint height [m] (to kZUnit).
  float zRunningMean() const {
    return static_cast<float>(static_cast<double>(zQuantized() + z_run_q_) * kZUnit);
  }
  bool hasHeight() const { return n_points_ > 0 || (flags() & kFlagFilled); }
  /// Adds one endpoint height z [m] to the running mean (and maybe to the height used).
  /// `from_below`: the endpoint's sensor was below it. A voxel whose endpoints all came from
  /// below is kFlagSeenFromBelow; the first endpoint from above clears the flag and replaces
  /// their heights, and later endpoints from below are not counted (the voxel holds a top face,
  /// whose height they are not).
  void addHeightSample(float z, bool from_below = false);
  /// Sets the height statistics directly (tactile fill, tests).
  void setHeightStats(float z_mean, uint16_t n);
  void clearHeightStats() {
    setZQuantized(0);
    n_points_ = 0;
    z_run_q_ = 0;
    setFlags(static_cast<uint8_t>(flags() & ~kFlagSeenFromBelow));
  }
  bool isSeenFromBelow() const { return flags() & kFlagSeenFromBelow; }

  // --- traversability -----------------------------------------------------------------------
  /// Score t in [0, 1], NaN when the voxel is not a scored surface voxel.
  float score() const { return static_cast<float>(dequantiseScore(t_q_)); }
  uint16_t scoreQuantized() const { return t_q_; }
  void setScore(float t) { t_q_ = quantiseScore(t); }
  /// t's 16-bit code: t clamped to [0, 1] in steps of 1/65534, kNoScore for NaN.
  static uint16_t quantiseScore(float t);
  /// The score a code stands for (NaN for kNoScore): the one reading of a code, wherever it is
  /// kept (node, index entry, kernel candidate). In double for the sums that weigh many codes;
  /// its float is the float nearest to code / 65534, as a float division would give.
  static double dequantiseScore(uint16_t q) {
    return q == kNoScore ? std::numeric_limits<double>::quiet_NaN()
                         : static_cast<double>(q) / 65534.0;
  }
  /// Variance of t as stored (see quantiseSigma2); NaN when not a surface voxel.
  float sigma2() const { return dequantiseSigma2(sigma2_q_); }
  void setSigma2(float v) { sigma2_q_ = quantiseSigma2(v); }
  uint16_t sigma2Quantized() const { return sigma2_q_; }
  void clearTraversability() {
    t_q_ = kNoScore;
    sigma2_q_ = kNoSigma2;
    setFlags(static_cast<uint8_t>(flags() & ~(kFlagSurface | kFlagLocalSupport)));
  }
  /// sigma2's 16-bit code: 0 for 0 (and anything below 2^-25), kNoSigma2 for NaN, else a
  /// float with 11 mantissa bits in [2^-24, 256): the value read back is within a relative
  /// 2^-12 of the value set, values at or over 256 (and +inf) saturate. Monotonic, and
  /// quantising a value read back gives the same code.
  static constexpr uint16_t kNoSigma2 = 0xFFFF;
  static uint16_t quantiseSigma2(float v);
  static float dequantiseSigma2(uint16_t q);

  // --- flags and touches --------------------------------------------------------------------
  uint8_t flags() const { return static_cast<uint8_t>(z_flags_ & kStoredFlags); }
  /// Keeps the kStoredFlags bits of f.
  void setFlags(uint8_t f) { z_flags_ = (z_flags_ & ~uint32_t{kStoredFlags}) | (f & kStoredFlags); }
  bool isTouched() const { return flags() & kFlagTouched; }
  bool isSurfaceFlag() const { return flags() & kFlagSurface; }
  uint8_t touchCount() const { return touch_count_; }
  /// Counts one touch (saturating at 255) and sets kFlagTouched; the time goes to the tree's
  /// side table (TravOcTree::touch).
  /// A touch is a contact from above: the voxel is a top face (kFlagSeenFromBelow cleared).
  void addTouch() {
    if (touch_count_ < 255) ++touch_count_;
    setFlags(static_cast<uint8_t>((flags() | kFlagTouched) & ~kFlagSeenFromBelow));
  }
  void setTouchCount(uint8_t count) {
    touch_count_ = count;
    if (count > 0) setFlags(static_cast<uint8_t>((flags() | kFlagTouched) & ~kFlagSeenFromBelow));
  }

  /// True when the node carries nothing but occupancy: the only nodes the pruning rule merges.
  bool hasPayload() const {
    return n_points_ != 0 || t_q_ != kNoScore || flags() != 0 || touch_count_ != 0;
  }

 private:
  // The height used, in kZUnit, as a 27-bit signed number above the 5 flag bits.
  static constexpr int kFlagBits = 5;
  int32_t zQuantized() const { return static_cast<int32_t>(z_flags_) >> kFlagBits; }
  void setZQuantized(int32_t q) {
    z_flags_ = (static_cast<uint32_t>(q) << kFlagBits) | (z_flags_ & kStoredFlags);
  }
  static int32_t quantiseZ(double z);

  // Ordered so that z_flags_ fills OcTreeNode's tail padding: 24 bytes in all.
  uint32_t z_flags_ = 0;
  uint16_t t_q_ = kNoScore;
  uint16_t sigma2_q_ = kNoSigma2;
  uint16_t n_points_ = 0;
  uint8_t touch_count_ = 0;
  int8_t z_run_q_ = 0;  // running mean - used height, in kZUnit
};

}  // namespace octotrav
