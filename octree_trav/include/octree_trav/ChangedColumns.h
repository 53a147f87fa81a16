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
///
/// One disc (the footprint's, which nearly every surface voxel's last estimate read) is also
/// kept as a bitmap of the columns it reaches: the changed columns, each widened by the disc.
/// Asking about that disc is one bit then, not a look-up per row of the disc.
class ChangedColumns {
 public:
  /// @param kept_disc_d2 the disc kept as a bitmap: offsets with dx^2 + dy^2 <= kept_disc_d2
  ///        [columns^2] (< 0: none)
  explicit ChangedColumns(const std::vector<octomap::OcTreeKey>& changed, int kept_disc_d2 = -1);

  /// Whether a changed column lies in the square |kx' - kx| <= r, |ky' - ky| <= r.
  bool anyWithin(int kx, int ky, int r) const;
  /// Whether a changed column lies in the disc (kx' - kx)^2 + (ky' - ky)^2 <= r^2 (row by row;
  /// binned boxes answer for the square).
  bool anyWithinDisc(int kx, int ky, int r) const;
  /// Whether a changed column lies in the kept disc around (kx, ky) (kept_disc_d2 >= 0 was
  /// given); in a binned box, whether one lies in the square around that disc.
  bool anyWithinKeptDisc(int kx, int ky) const;

 private:
  int x0_ = 0, y0_ = 0, w_ = 0, h_ = 0;
  unsigned shift_ = 0;
  bool anyInBins(int xa, int xb, int ya, int yb) const;
  void buildDisc(const std::vector<uint32_t>& columns);
  std::vector<uint32_t> sat_;  // (w_ + 1) x (h_ + 1), row-major, first row and column 0
  // The widened columns: rows of disc_words_ 64-bit words over [x0_ - r, x0_ + w_ + r) x
  // [y0_ - r, y0_ + h_ + r), r = disc_r_ = isqrt(disc_d2_) (kept only when the box is not
  // binned).
  int disc_d2_ = -1, disc_r_ = -1;
  std::size_t disc_words_ = 0;
  std::vector<uint64_t> disc_;
};

}  // namespace octotrav
