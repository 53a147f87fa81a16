#include "octree_trav/ChangedColumns.h"

#include <algorithm>
#include <climits>
#include <cstdlib>

#include "octree_trav/VoxelIndex.h"

namespace octotrav {

namespace {
constexpr std::size_t kMaxBins = std::size_t{1} << 22;
}

ChangedColumns::ChangedColumns(const std::vector<octomap::OcTreeKey>& changed, int kept_disc_d2) {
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
  // Each changed column once (box-relative, packed), for the disc's bitmap.
  std::vector<uint32_t> columns;
  if (kept_disc_d2 >= 0) {
    disc_d2_ = kept_disc_d2;
    disc_r_ = VoxelIndex::isqrt(kept_disc_d2);
  }
  const bool disc = kept_disc_d2 >= 0 && shift_ == 0;
  for (const auto& k : changed) {
    const int x = (k[0] >> shift_) - x0_, y = (k[1] >> shift_) - y0_;
    uint32_t& bin = sat_[(std::size_t(y) + 1) * stride + std::size_t(x) + 1];
    if (disc && bin == 0u) columns.push_back((static_cast<uint32_t>(y) << 16) | uint32_t(x));
    bin = 1u;
  }
  if (disc) buildDisc(columns);
  for (int y = 1; y <= h_; ++y) {
    uint32_t row = 0;
    for (int x = 1; x <= w_; ++x) {
      row += sat_[std::size_t(y) * stride + std::size_t(x)];
      sat_[std::size_t(y) * stride + std::size_t(x)] =
          row + sat_[std::size_t(y - 1) * stride + std::size_t(x)];
    }
  }
}

void ChangedColumns::buildDisc(const std::vector<uint32_t>& columns) {
  const int r = disc_r_;
  const std::size_t width = std::size_t(w_) + 2 * std::size_t(r);
  disc_words_ = (width + 63) / 64;
  disc_.assign(disc_words_ * (std::size_t(h_) + 2 * std::size_t(r)), 0u);
  // The disc's half-width per row offset: floor(sqrt(d2 - dy^2)).
  std::vector<int> half(static_cast<std::size_t>(r) + 1);
  for (int dy = 0, w = r; dy <= r; ++dy) {
    while (w * w > disc_d2_ - dy * dy) --w;
    half[static_cast<std::size_t>(dy)] = w;
  }
  const auto setSpan = [&](std::size_t row, std::size_t a, std::size_t b) {  // bits [a, b]
    uint64_t* words = disc_.data() + row * disc_words_;
    const std::size_t wa = a >> 6, wb = b >> 6;
    const uint64_t first = ~uint64_t{0} << (a & 63);
    const uint64_t last = ~uint64_t{0} >> (63 - (b & 63));
    if (wa == wb) {
      words[wa] |= first & last;
      return;
    }
    words[wa] |= first;
    for (std::size_t i = wa + 1; i < wb; ++i) words[i] = ~uint64_t{0};
    words[wb] |= last;
  };
  // In the bitmap's frame a changed column at box (x, y) is at (x + r, y + r): its disc spans
  // rows y .. y + 2r, and in row y + r + dy the bits x + r - w .. x + r + w.
  for (const uint32_t c : columns) {
    const std::size_t x = c & 0xFFFFu, y = c >> 16;
    for (int dy = -r; dy <= r; ++dy) {
      const std::size_t w = static_cast<std::size_t>(half[static_cast<std::size_t>(std::abs(dy))]);
      setSpan(y + static_cast<std::size_t>(r + dy), x + static_cast<std::size_t>(r) - w,
              x + static_cast<std::size_t>(r) + w);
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

bool ChangedColumns::anyWithinKeptDisc(int kx, int ky) const {
  if (sat_.empty()) return false;
  if (disc_.empty()) return anyWithin(kx, ky, std::max(0, disc_r_));
  const int r = disc_r_;
  const int x = kx - x0_ + r, y = ky - y0_ + r;
  if (x < 0 || y < 0 || x >= w_ + 2 * r || y >= h_ + 2 * r) return false;
  const uint64_t word = disc_[std::size_t(y) * disc_words_ + (std::size_t(x) >> 6)];
  return (word >> (x & 63)) & 1u;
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
