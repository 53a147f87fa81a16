#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace octotrav {

/// Objects keyed by a cell (cx, cy) in [0, 2^13)^2 (the 8 x 8-column cells of the whole key
/// range), in a two-level table: 128 x 128 tiles of 64 x 64 slots, a tile allocated when its
/// first object comes. A look-up is two dependent loads with no hashing and no division (the
/// estimator looks cells up millions of times per scan), and the first level (128 KiB) stays in
/// cache; a 50 x 50 m site at 0.05 m needs 4 tiles (128 KiB).
template <typename T>
class SparseCellGrid {
 public:
  static constexpr int kSideBits = 13;  ///< cells per axis: 2^13 (= 65536 keys / 8)
  static constexpr int kTileBits = 6;   ///< slots per tile axis: 64
  static constexpr int kTopBits = kSideBits - kTileBits;

  /// The object at (cx, cy), or null. Out-of-range cells hold nothing.
  T* find(int cx, int cy) const {
    if (static_cast<unsigned>(cx) >> kSideBits || static_cast<unsigned>(cy) >> kSideBits) {
      return nullptr;
    }
    const Tile* t = top_[topIndex(cx, cy)].get();
    return t ? t->slots[slotIndex(cx, cy)].get() : nullptr;
  }

  /// The object at (cx, cy), default-constructed when absent. (cx, cy) must be in range.
  T& findOrCreate(int cx, int cy) {
    std::unique_ptr<Tile>& t = top_[topIndex(cx, cy)];
    if (!t) t = std::make_unique<Tile>();
    std::unique_ptr<T>& s = t->slots[slotIndex(cx, cy)];
    if (!s) {
      s = std::make_unique<T>();
      ++t->used;
      ++size_;
    }
    return *s;
  }

  /// Drops the object at (cx, cy) (and its tile when that empties).
  void erase(int cx, int cy) {
    std::unique_ptr<Tile>& t = top_[topIndex(cx, cy)];
    if (!t) return;
    std::unique_ptr<T>& s = t->slots[slotIndex(cx, cy)];
    if (!s) return;
    s.reset();
    --size_;
    if (--t->used == 0) t.reset();
  }

  void clear() {
    for (auto& t : top_) t.reset();
    size_ = 0;
  }
  std::size_t size() const { return size_; }

  /// Calls f(cx, cy, const T&) for every object, tile by tile (no particular order).
  template <typename F>
  void forEach(F&& f) const {
    for (std::size_t ti = 0; ti < top_.size(); ++ti) {
      const Tile* t = top_[ti].get();
      if (!t) continue;
      const int tx = static_cast<int>(ti & ((1u << kTopBits) - 1));
      const int ty = static_cast<int>(ti >> kTopBits);
      for (std::size_t si = 0; si < t->slots.size(); ++si) {
        if (!t->slots[si]) continue;
        const int cx = (tx << kTileBits) | static_cast<int>(si & ((1u << kTileBits) - 1));
        const int cy = (ty << kTileBits) | static_cast<int>(si >> kTileBits);
        f(cx, cy, *t->slots[si]);
      }
    }
  }

 private:
  struct Tile {
    std::array<std::unique_ptr<T>, std::size_t{1} << (2 * kTileBits)> slots;
    std::size_t used = 0;
  };
  static std::size_t topIndex(int cx, int cy) {
    return (static_cast<std::size_t>(cy >> kTileBits) << kTopBits) |
           static_cast<std::size_t>(cx >> kTileBits);
  }
  static std::size_t slotIndex(int cx, int cy) {
    const int m = (1 << kTileBits) - 1;
    return (static_cast<std::size_t>(cy & m) << kTileBits) | static_cast<std::size_t>(cx & m);
  }

  std::vector<std::unique_ptr<Tile>> top_ =
      std::vector<std::unique_ptr<Tile>>(std::size_t{1} << (2 * kTopBits));
  std::size_t size_ = 0;
};

}  // namespace octotrav
