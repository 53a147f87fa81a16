#include "octree_trav/ChangedColumns.h"

#include <algorithm>
#include <climits>
#include <cmath>

namespace octotrav {

namespace {
constexpr std::size_t kMaxBins = std::size_t{1} << 22;
}

ChangedColumns::ChangedColumns(const std::vector<octomap::OcTreeKey>& changed) {
  if (changed.empty()) return;
  int xmin = INT_MAX, ymin = INT_MAX, xmax = INT_MIN, ymax = INT_MIN;
  for (const auto& k : changed) {
    xmin = std::min<int>(xmin, k[0]);
    xmax = std::max<int>(xmax, k[0]);
    ymin = std::min<int>(ymin, k[1]);
    ymax = std::max<int>(ymax, k[1]);
  }
  for (;;) {
    x0_ = xmin >> shift_;
    y0_ = ymin >> shift_;
    w_ = (xmax >> shift_) - x0_ + 1;
    h_ = (ymax >> shift_) - y0_ + 1;
    if (std::size_t(w_) * std::size_t(h_) <= kMaxBins) break;
    ++shift_;
  }
  const std::size_t stride = std::size_t(w_) + 1;
  sat_.assign(stride * (std::size_t(h_) + 1), 0u);
  for (const auto& k : changed) {
    const int x = (k[0] >> shift_) - x0_, y = (k[1] >> shift_) - y0_;
    sat_[(std::size_t(y) + 1) * stride + std::size_t(x) + 1] = 1u;
  }
  for (int y = 1; y <= h_; ++y) {
    uint32_t row = 0;
    for (int x = 1; x <= w_; ++x) {
      row += sat_[std::size_t(y) * stride + std::size_t(x)];
      sat_[std::size_t(y) * stride + std::size_t(x)] =
          row + sat_[std::size_t(y - 1) * stride + std::size_t(x)];
    }
  }
}

bool ChangedColumns::anyInBins(int xa, int xb, int ya, int yb) const {
  xa = std::max(0, xa - x0_);
  xb = std::min(w_ - 1, xb - x0_);
  ya = std::max(0, ya - y0_);
  yb = std::min(h_ - 1, yb - y0_);
  if (xa > xb || ya > yb) return false;
  const std::size_t stride = std::size_t(w_) + 1;
  const auto at = [&](int x, int y) { return sat_[std::size_t(y) * stride + std::size_t(x)]; };
  return at(xb + 1, yb + 1) - at(xa, yb + 1) - at(xb + 1, ya) + at(xa, ya) > 0;
}

bool ChangedColumns::anyWithin(int kx, int ky, int r) const {
  if (sat_.empty()) return false;
  return anyInBins((kx - r) >> shift_, (kx + r) >> shift_, (ky - r) >> shift_, (ky + r) >> shift_);
}

bool ChangedColumns::anyWithinDisc(int kx, int ky, int r) const {
  if (sat_.empty()) return false;
  if (shift_ > 0 || r <= 0) return anyWithin(kx, ky, r);
  if (!anyWithin(kx, ky, r)) return false;
  // Rows from the middle out (a change near the voxel is found first), each row's half-width
  // floor(sqrt(r^2 - dy^2)) by integer steps down from the last.
  int w = r;
  for (int dy = 0; dy <= r; ++dy) {
    while (w * w > r * r - dy * dy) --w;
    if (anyInBins(kx - w, kx + w, ky + dy, ky + dy)) return true;
    if (dy > 0 && anyInBins(kx - w, kx + w, ky - dy, ky - dy)) return true;
  }
  return false;
}

}  // namespace octotrav
