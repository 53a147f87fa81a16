#pragma once

// OcTreeKey.h is not self-contained: it needs these first.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>

namespace octotrav {

/// The columns (kx, ky) that changed in one update, as a summed-area table over their bounding
/// box, so that "did anything change within r columns of here?" costs four look-ups whatever
/// the number of changes. Large boxes are binned (2^s columns a bin), which only ever answers
/// yes more often (a voxel recomputed for nothing), never no wrongly.
class ChangedColumns {
 public:
  explicit ChangedColumns(const std::vector<octomap::OcTreeKey>& changed);

  /// Whether a changed column lies in the square |kx' - kx| <= r, |ky' - ky| <= r.
  bool anyWithin(int kx, int ky, int r) const;
  /// Whether a changed column lies in the disc (kx' - kx)^2 + (ky' - ky)^2 <= r^2 (row by row;
  /// binned boxes answer for the square).
  bool anyWithinDisc(int kx, int ky, int r) const;

 private:
  int x0_ = 0, y0_ = 0, w_ = 0, h_ = 0;
  unsigned shift_ = 0;
  bool anyInBins(int xa, int xb, int ya, int yb) const;
  std::vector<uint32_t> sat_;  // (w_ + 1) x (h_ + 1), row-major, first row and column 0
};

}  // namespace octotrav
