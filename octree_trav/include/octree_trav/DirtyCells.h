#pragma once

#include <algorithm>
#include <array>
#include <climits>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace octotrav {

/// The index cells (8 x 8 columns, (cx, cy) in [0, 2^13)^2) an update must look at, each with
/// the kz range that may depend on a change and a lower bound of its distance to one. Each
/// changed cell marks the few hundred cells within reach of it, so the marks go into dense
/// tiles of 64 x 64 cells (no hashing per mark; a scan's changes meet a few tiles); the tiles
/// are kept for the next update.
class DirtyCells {
 public:
  struct Range {
    int lo = INT_MAX, hi = INT_MIN;  ///< kz range (empty: lo > hi)
    int dist = INT_MAX;              ///< lower bound of the distance to a change [voxel edges]
  };
  static constexpr int kSideBits = 13;  ///< cells per axis: 2^13 (65536 keys / 8)

  /// Forgets every mark.
  void clear() {
    for (std::size_t i = 0; i < used_; ++i) top_[tiles_[i].top] = 0;
    used_ = 0;
  }

  /// Widens cell (cx, cy)'s range to [lo, hi] and lowers its distance to dist; cells out of
  /// range are ignored.
  void add(int cx, int cy, int lo, int hi, int dist) {
    if (static_cast<unsigned>(cx) >> kSideBits || static_cast<unsigned>(cy) >> kSideBits) return;
    const std::size_t t = (static_cast<std::size_t>(cy >> kTileBits) << kTopBits) |
                          static_cast<std::size_t>(cx >> kTileBits);
    if (top_.empty()) top_.assign(std::size_t{1} << (2 * kTopBits), 0u);
    uint32_t& slot = top_[t];
    if (slot == 0) {
      if (used_ == tiles_.size()) tiles_.emplace_back();
      Tile& fresh = tiles_[used_++];
      fresh.top = static_cast<uint32_t>(t);
      fresh.cells.fill(Range{});
      slot = static_cast<uint32_t>(used_);
    }
    Range& r = tiles_[slot - 1].cells[(static_cast<std::size_t>(cy & kMask) << kTileBits) |
                                      static_cast<std::size_t>(cx & kMask)];
    r.lo = std::min(r.lo, lo);
    r.hi = std::max(r.hi, hi);
    r.dist = std::min(r.dist, dist);
  }

  /// Calls f(cx, cy, const Range&) for every marked cell: tiles by (ty, tx), cells in a tile by
  /// (cy, cx), so the order depends on the marks alone.
  template <typename F>
  void forEach(F&& f) const {
    std::vector<const Tile*> order;
    order.reserve(used_);
    for (std::size_t i = 0; i < used_; ++i) order.push_back(&tiles_[i]);
    std::sort(order.begin(), order.end(),
              [](const Tile* a, const Tile* b) { return a->top < b->top; });
    for (const Tile* t : order) {
      const int tx = static_cast<int>(t->top & ((1u << kTopBits) - 1));
      const int ty = static_cast<int>(t->top >> kTopBits);
      for (std::size_t i = 0; i < t->cells.size(); ++i) {
        const Range& r = t->cells[i];
        if (r.lo > r.hi) continue;
        f((tx << kTileBits) | static_cast<int>(i & kMask),
          (ty << kTileBits) | static_cast<int>(i >> kTileBits), r);
      }
    }
  }

 private:
  static constexpr int kTileBits = 6;  // 64 x 64 cells a tile
  static constexpr int kTopBits = kSideBits - kTileBits;
  static constexpr int kMask = (1 << kTileBits) - 1;
  struct Tile {
    uint32_t top = 0;  // its index in top_: (ty << kTopBits) | tx
    std::array<Range, std::size_t{1} << (2 * kTileBits)> cells;
  };
  std::vector<Tile> tiles_;  // [0, used_) in use
  std::size_t used_ = 0;
  std::vector<uint32_t> top_;  // per tile of the key range: its index in tiles_ + 1 (0: none)
};

}  // namespace octotrav
