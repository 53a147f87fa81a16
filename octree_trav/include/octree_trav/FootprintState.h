#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "octree_trav/PlaneMoments.h"

namespace octotrav {

/// What the gathers of a surface voxel's estimate found, kept as sums and counts that a changed
/// voxel adds to and takes from: the footprint (the first gather), and for a support that grew,
/// each larger disc it grew through. The sums are exact (PlaneMoments): updated change by change
/// they hold the same bits as new gathers.
struct FootprintState {
  static constexpr int kFaceWords = 8;  ///< squares of up to 512 columns (res >= 0.035 m at 0.35 m)

  /// One disc a support grew through beyond the footprint.
  struct Level {
    PlaneMoments plane;    ///< the surface voxels of the whole disc within the band, its kernel
    int32_t seen[8] = {};  ///< per sector, voxels within [-band, clearance] in its ring only
  };

  /// The surface voxels of the footprint within the band.
  PlaneMoments plane;
  /// Of those, the ones more than the level tolerance above the voxel, and below it: the ground
  /// at and below the voxel's level is plane less above, at and above it plane less below.
  PlaneMoments above, below;
  /// The geometric step for each allowance slope a_k (kStepAllowances of them, 0 to s* in
  /// TraversabilityEstimator::kAllowanceStep): max(0, max |dz| - d tan(a_k)) over the footprint's
  /// ground (the band, and lower ground to the drop depth). Maxima, so taking away a voxel that
  /// attains one cannot be folded in (the estimate is made anew).
  static constexpr int kStepAllowances = 10;
  std::array<double, kStepAllowances> h_geom{};
  int32_t seen[8] = {};   ///< per sector, voxels within [-band, clearance] of the voxel
  int32_t obstacles = 0;  ///< voxels within (step, clearance] above it, any column
  /// Footprint columns (by offset, row major over the square around the voxel) holding a
  /// surface voxel within (0, band] above it with a voxel right below: where a rising face can
  /// stand (the rising-face rule reads only these).
  uint64_t face_columns[kFaceWords] = {};
  /// The largest rise of those faces (top less foot, before the slope's allowance), and the
  /// column that holds it (-1: no face): a maximum, kept with where it is, so that a change
  /// elsewhere is compared with it and only a change of that column reads the others again.
  double face_rise = -std::numeric_limits<double>::infinity();
  int32_t face_at = -1;
  /// Footprint columns (the same offsets) seen through: ground more than a step below the
  /// voxel, down to the drop depth, under something at the voxel's level seen from above
  /// (TraversabilityEstimator::seenThrough), and how many there are.
  uint64_t seen_through[kFaceWords] = {};
  int32_t seen_through_count = 0;
  /// Footprint columns (the same offsets) holding a voxel within the read range: the others are
  /// where a drop may have been seen (TraversabilityEstimator::dropSectors).
  uint64_t occupied_columns[kFaceWords] = {};
  bool valid = false;  ///< holds the gathers of the index as it is
  /// The discs the support grew through, smallest first; it ended at the last one (empty: it
  /// stayed at the footprint).
  std::vector<Level> grown;
};

}  // namespace octotrav
