#pragma once

#include <cstdint>
#include <limits>

namespace octotrav {

/// What the first gather of a surface voxel's estimate (its footprint) found, kept as sums and
/// counts that a changed voxel in the footprint adds to and takes from. The plane's moments
/// are integers (weights in 2^-16 of the kernel times the endpoint count, offsets in columns
/// and heights in res / 16, the unit heights are quantised to), so the sums are exact and do
/// not depend on the order of the additions: updated change by change they hold the same bits
/// as a new gather.
struct FootprintState {
  static constexpr int kFaceWords = 8;  ///< squares of up to 512 columns (res >= 0.035 m at 0.35 m)

  /// Plane moments of the surface voxels within the band: sum of w, w x, w y, w z, then the
  /// upper triangle of w p p^T (x, y, z relative to the voxel).
  int64_t s0 = 0, sx = 0, sy = 0, sz = 0;
  int64_t sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;
  /// The geometric step, max(0, max |dz| - d tan(s*)) over those voxels: a maximum, so taking
  /// away a voxel that attains it cannot be folded in (the estimate is made anew).
  double h_geom = 0.0;
  int32_t count = 0;      ///< those voxels with a positive weight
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
  bool valid = false;  ///< holds the footprint of the index as it is
};

}  // namespace octotrav
