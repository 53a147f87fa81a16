#pragma once

namespace octotrav {

/// A surface voxel of a column that stands on a stack of occupied voxels: the top of a face the
/// rising-face rule can read in a footprint (TraversabilityEstimator), with the heights the
/// rule compares. Found once per column for an update's changed columns, so that each voxel
/// whose footprint holds the column compares heights instead of reading the column again.
struct ColumnFace {
  int kz = 0;         ///< the top voxel's key
  float z = 0.f;      ///< its height
  double top = 0.0;   ///< where the face ends [m]
  double foot = 0.0;  ///< where its stack starts [m]
};

}  // namespace octotrav
