#pragma once

#include <cstdint>

namespace octotrav {

/// Voxel flags. kTouched is public (the wire's and the CLI's `touched`); the others describe how
/// a voxel came to be.
enum VoxelFlag : uint8_t {
  kFlagTouched = 0x01,   ///< a tactile contact above threshold verified this voxel
  kFlagSurface = 0x02,   ///< occupied with the voxel above not occupied (cached by the estimator)
  kFlagFilled = 0x04,    ///< created by tactile fill where the LiDAR never saw the ground
  kFlagInferred = 0x08,  ///< answers only: predicted for a column with no voxel (between rings)
  /// Every LiDAR endpoint in the voxel came from a sensor below it: a face seen only from below
  /// (the underside of a deck or a table, a ceiling), never ground. A hit from above or a touch
  /// clears it.
  kFlagSeenFromBelow = 0x10,
};

}  // namespace octotrav
