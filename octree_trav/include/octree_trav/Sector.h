#pragma once

namespace octotrav {

/// The 45-degree sector, 0..7 counter-clockwise from +x, of a non-zero column offset: sector k
/// holds the angles [k * 45, (k + 1) * 45) degrees. Integer comparisons only (no atan2 in the
/// estimator's innermost loop), exact on the diagonals.
inline int sectorOf(int dx, int dy) {
  const int ax = dx < 0 ? -dx : dx, ay = dy < 0 ? -dy : dy;
  if (dy > 0 || (dy == 0 && dx > 0)) {  // [0, 180)
    if (dx > 0) return ay < ax ? 0 : 1;
    return ay > ax ? 2 : 3;
  }
  if (dx < 0) return ay < ax ? 4 : 5;  // [180, 360)
  return ay > ax ? 6 : 7;
}

}  // namespace octotrav
