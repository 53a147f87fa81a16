#pragma once

#include <cstdint>

namespace octotrav {

/// Voxel flags. kTouched is public (the wire's and the CLI's `touched`); the others describe how
/// a voxel came to be. The first five are a node's (stored in .ot files, TravOcTreeNode's
/// kStoredFlags); kFlagInferred is an answer's only. Each has a bit of its own, so that no
/// reader of either mistakes one for the other.
enum VoxelFlag : uint8_t {
  kFlagTouched = 0x01,  ///< a tactile contact above threshold verified this voxel
  kFlagSurface = 0x02,  ///< occupied with the voxel above not occupied (cached by the estimator)
  kFlagFilled = 0x04,   ///< created by tactile fill where the LiDAR never saw the ground
  /// The map's own bookkeeping, never in an answer: the stored score's support stayed at the
  /// footprint radius, so no change farther away can alter it. A loaded map reads it back as the
  /// voxel's reach (docs/traversability.md).
  kFlagLocalSupport = 0x08,
  /// Every LiDAR endpoint in the voxel came from a sensor below it: a face seen only from below
  /// (the underside of a deck or a table, a ceiling), never ground. A hit from above or a touch
  /// clears it.
  kFlagSeenFromBelow = 0x10,
  /// Answers only, never stored: predicted for a column with no voxel (between rings).
  kFlagInferred = 0x20,
};

/// The flags an answer carries (docs/cli.md: touched, filled, inferred).
constexpr uint8_t kAnswerFlags = kFlagTouched | kFlagFilled | kFlagInferred;

}  // namespace octotrav
