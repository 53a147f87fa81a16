#pragma once

#include <cstdint>

namespace octotrav {

/// The moments of weighted points that a plane is fitted to, as exact integers: weights in
/// 2^-16 of the kernel times the endpoint count, offsets in columns and heights in res / 16
/// (the unit heights are quantised to). Sums of integers do not depend on the order of the
/// additions: updated point by point they hold the same bits as a new sum.
struct PlaneMoments {
  /// Sum of w, w x, w y, w z, then the upper triangle of w p p^T (p relative to the voxel).
  int64_t s0 = 0, sx = 0, sy = 0, sz = 0;
  int64_t sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;
  int32_t count = 0;  ///< points with a positive weight

  /// Adds (sign 1) or takes away (sign -1) a point of weight w > 0.
  void add(int64_t w, int64_t x, int64_t y, int64_t z, int sign) {
    w *= sign;
    s0 += w;
    sx += w * x;
    sy += w * y;
    sz += w * z;
    sxx += w * x * x;
    sxy += w * x * y;
    sxz += w * x * z;
    syy += w * y * y;
    syz += w * y * z;
    szz += w * z * z;
    count += sign;
  }
  /// The moments of these points less those of `part`, a subset of them.
  PlaneMoments without(const PlaneMoments& part) const {
    PlaneMoments m = *this;
    m.s0 -= part.s0;
    m.sx -= part.sx;
    m.sy -= part.sy;
    m.sz -= part.sz;
    m.sxx -= part.sxx;
    m.sxy -= part.sxy;
    m.sxz -= part.sxz;
    m.syy -= part.syy;
    m.syz -= part.syz;
    m.szz -= part.szz;
    m.count -= part.count;
    return m;
  }
};

}  // namespace octotrav
