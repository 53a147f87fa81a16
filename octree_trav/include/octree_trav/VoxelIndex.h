#pragma once

// OcTreeKey.h is not self-contained: it needs these first.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "octree_trav/SparseCellGrid.h"
#include "octree_trav/VoxelFlags.h"

namespace octotrav {

/// One occupied leaf voxel as the estimator sees it.
struct IndexedVoxel {
  uint16_t kx = 0, ky = 0, kz = 0;
  uint16_t n = 0;           ///< LiDAR endpoints in the voxel
  float z = 0.f;            ///< height used for geometry [m]: endpoint mean, else the centre
  uint8_t flags = 0;        ///< VoxelFlag bits of the node (kFlagSurface kept current here)
  uint8_t touches = 0;      ///< tactile touch count
  uint16_t t_q = 0xFFFF;    ///< quantised score, as in the node
  uint16_t reach = 0xFFFF;  ///< support radius of the last estimate [voxel edges, rounded up]:
                            ///< changes farther away cannot change it (0xFFFF: not estimated)
  /// The node's own surface flag (kNodeSurface) and local-support flag (kNodeLocalSupport), as
  /// the last estimate wrote them (with t_q and sigma2, what the node holds: an estimate that
  /// leaves them as they are is not written). Apart from `flags`, whose kFlagSurface is the
  /// column as it is now, which the node's may not yet be.
  uint8_t node_bits = 0;
  static constexpr uint8_t kNodeSurface = 1, kNodeLocalSupport = 2;
  float sigma2 = 0.f;  ///< variance, as in the node (NaN when not a surface voxel)

  bool surface() const { return flags & kFlagSurface; }

  octomap::OcTreeKey key() const { return octomap::OcTreeKey(kx, ky, kz); }
};
static_assert(sizeof(IndexedVoxel) == 24, "an index entry fills 24 bytes (node_bits: padding)");

/// A spatial index of the occupied leaf voxels of the tree, in cells of 8 x 8 columns. A cell
/// keeps its voxels column by column (sorted by (ky, kx, kz)) with the offset of each column, so
/// a disc or a column is read without scanning the cell's other columns. It is derived data:
/// rebuilt from the tree on load, kept in step with it after each change. Iteration order is
/// canonical (cells by (cy, cx), voxels in cell order), so every computation over it is
/// deterministic whatever the update history.
class VoxelIndex {
 public:
  static constexpr int kCellBits = 3;
  static constexpr int kCellSide = 1 << kCellBits;
  static constexpr int kCellColumns = kCellSide * kCellSide;

  void clear() {
    cells_.clear();
    size_ = 0;
  }
  std::size_t size() const { return size_; }

  /// Inserts or replaces the voxel at v's key.
  void upsert(const IndexedVoxel& v);
  /// Removes the voxel at key; returns whether it was there.
  bool erase(const octomap::OcTreeKey& key);
  const IndexedVoxel* find(const octomap::OcTreeKey& key) const;
  IndexedVoxel* findMutable(const octomap::OcTreeKey& key) {
    return const_cast<IndexedVoxel*>(static_cast<const VoxelIndex*>(this)->find(key));
  }
  /// Occupied-voxel cells (8 x 8 columns) as (cx, cy) pairs, for dirty-region bookkeeping.
  static uint32_t cellOf(int kx, int ky) { return cellKey(kx >> kCellBits, ky >> kCellBits); }
  /// Calls f for the voxels of cell (cx, cy) with kz in [kz_lo, kz_hi], in cell order.
  template <typename F>
  void forEachInCell(int cx, int cy, int kz_lo, int kz_hi, F&& f) const;
  bool contains(const octomap::OcTreeKey& key) const { return find(key) != nullptr; }

  /// Calls f(const IndexedVoxel&) for each voxel whose column centre lies within r_vox voxel
  /// edges of column (kx, ky) and whose kz is in [kz_lo, kz_hi]. With d2_min >= 0, only the
  /// columns farther than sqrt(d2_min) (an annulus: what a grown disc adds to a smaller one).
  template <typename F>
  void forEachInDisc(int kx, int ky, double r_vox, int kz_lo, int kz_hi, F&& f,
                     int d2_min = -1) const;
  /// The same voxels column by column: f(dx, dy, first, last) for each column of the disc that
  /// holds voxels in [kz_lo, kz_hi] ([first, last), bottom up), dx and dy its offset from
  /// (kx, ky); so what depends on the column alone is computed once per column. The order is
  /// forEachInDisc's. A column's voxels are consecutive entries, one per occupied level.
  template <typename F>
  void forEachColumnInDisc(int kx, int ky, double r_vox, int kz_lo, int kz_hi, F&& f,
                           int d2_min = -1) const;

  /// The largest squared column distance [voxel edges^2] inside a disc of radius r_vox:
  /// distances between columns are integers, so d2 <= r_vox^2 iff d2 <= floor(r_vox^2) (with a
  /// tolerance: 0.35 / 0.05 is 6.999...).
  static int discD2(double r_vox) { return static_cast<int>(std::floor(r_vox * r_vox + 1e-9)); }
  /// floor(sqrt(n)), exact: the half side of the square around a disc of squared radius n, so
  /// that the columns at (+-r, 0) and (0, +-r) are in.
  static int isqrt(int n) {
    if (n <= 0) return 0;
    int r = static_cast<int>(std::sqrt(static_cast<double>(n)));
    while (r * r > n) --r;
    while ((r + 1) * (r + 1) <= n) ++r;
    return r;
  }

  /// Whether cell (cx, cy) may hold voxels with kz in [kz_lo, kz_hi] (false: it holds none; the
  /// test is by blocks of levels, so true may still find none).
  bool cellMayHold(int cx, int cy, int kz_lo, int kz_hi) const {
    const Cell* c = cell(cx, cy);
    return c && (c->levels & levelMask(kz_lo, kz_hi));
  }

  /// Calls f for the voxels of one column with kz in [kz_lo, kz_hi], bottom up.
  template <typename F>
  void forEachInColumn(int kx, int ky, int kz_lo, int kz_hi, F&& f) const;

  /// The voxels of one column with kz in [kz_lo, kz_hi]: [first, last), bottom up, consecutive
  /// entries (first == last: none).
  void columnVoxels(int kx, int ky, int kz_lo, int kz_hi, const IndexedVoxel*& first,
                    const IndexedVoxel*& last) const {
    first = last = nullptr;
    if (kz_hi < kz_lo) return;
    const Cell* c = cell(kx >> kCellBits, ky >> kCellBits);
    if (c) columnRange(*c, columnOf(kx, ky), kz_lo, kz_hi, first, last);
  }

  /// Calls f for every voxel, in canonical order.
  template <typename F>
  void forEach(F&& f) const;

 private:
  struct Cell {
    std::vector<IndexedVoxel> voxels;  ///< column by column, each column bottom up
    /// voxels[i].kz, packed: a read finds its height range in a column among 2-byte keys, not
    /// 24-byte entries (a 3.2 m disc reads hundreds of cells, mostly out of cache)
    std::vector<uint16_t> kz;
    /// voxels of column c (c = (ky & 7) * 8 + (kx & 7)) are [begin[c], begin[c + 1])
    std::array<uint32_t, kCellColumns + 1> begin{};
    /// bit c set: column c holds voxels (a wide disc over a sparse map skips the empty ones
    /// eight at a time)
    uint64_t columns = 0;
    /// bit b set: a voxel with (kz >> 3) % 64 == b (a wide disc skips the cells that hold
    /// nothing at the heights it reads: the other storey, the ceiling, above a far ring)
    uint64_t levels = 0;
  };
  static constexpr int kLevelBits = 3;  // kz >> 3: blocks of 8 levels
  static uint64_t levelBit(int kz) { return uint64_t{1} << ((kz >> kLevelBits) & 63); }
  /// The level bits a read of [kz_lo, kz_hi] may meet.
  static uint64_t levelMask(int kz_lo, int kz_hi) {
    const int b0 = kz_lo >> kLevelBits, b1 = kz_hi >> kLevelBits;
    if (b1 - b0 >= 63) return ~uint64_t{0};
    uint64_t m = 0;
    for (int b = b0; b <= b1; ++b) m |= uint64_t{1} << (b & 63);
    return m;
  }
  /// Recomputes c.levels from its voxels (after an erase).
  static void refreshLevels(Cell& c) {
    c.levels = 0;
    for (const IndexedVoxel& v : c.voxels) c.levels |= levelBit(v.kz);
  }
  /// Bits lo..hi (0 <= lo <= hi <= 7) of a cell row.
  static uint32_t rowBits(int lo, int hi) { return (0xFFu >> (7 - hi)) & (0xFFu << lo); }
  static uint32_t cellKey(int cx, int cy) {
    return (static_cast<uint32_t>(cx) << 16) | static_cast<uint32_t>(cy);
  }
  static int columnOf(int kx, int ky) {
    return ((ky & (kCellSide - 1)) << kCellBits) | (kx & (kCellSide - 1));
  }
  const Cell* cell(int cx, int cy) const { return cells_.find(cx, cy); }
  /// The voxels of column col of cell c with kz in [kz_lo, kz_hi].
  static void columnRange(const Cell& c, int col, int kz_lo, int kz_hi, const IndexedVoxel*& first,
                          const IndexedVoxel*& last) {
    const uint16_t* z = c.kz.data();
    const uint16_t* b = z + c.begin[col];
    const uint16_t* e = z + c.begin[col + 1];
    if (e - b > 8) {
      b = std::lower_bound(b, e, kz_lo, [](uint16_t k, int lo) { return k < lo; });
    } else {
      while (b != e && *b < kz_lo) ++b;
    }
    const uint16_t* x = b;
    while (x != e && *x <= kz_hi) ++x;
    first = c.voxels.data() + (b - z);
    last = c.voxels.data() + (x - z);
  }

  SparseCellGrid<Cell> cells_;
  std::size_t size_ = 0;
};

template <typename F>
void VoxelIndex::forEachInDisc(int kx, int ky, double r_vox, int kz_lo, int kz_hi, F&& f,
                               int d2_min) const {
  forEachColumnInDisc(
      kx, ky, r_vox, kz_lo, kz_hi,
      [&f](int, int, const IndexedVoxel* b, const IndexedVoxel* e) {
        for (; b != e; ++b) f(*b);
      },
      d2_min);
}

template <typename F>
void VoxelIndex::forEachColumnInDisc(int kx, int ky, double r_vox, int kz_lo, int kz_hi, F&& f,
                                     int d2_min) const {
  if (kz_hi < kz_lo || r_vox < 0.0) return;
  const int r2i = discD2(r_vox);
  const int r = isqrt(r2i);
  const int x0 = std::max(0, kx - r), x1 = std::min(65535, kx + r);
  const int y0 = std::max(0, ky - r), y1 = std::min(65535, ky + r);
  const uint64_t levels = levelMask(kz_lo, kz_hi);
  // Each row's half-widths, isqrt(r2i - dy^2) and isqrt(d2_min - dy^2) (-1: no inner part),
  // once per row offset (a row meets several cells); integer steps from the widest row in.
  constexpr int kTabulated = 255;
  std::array<int16_t, kTabulated + 1> half_w, half_wi;
  const bool tabulated = r <= kTabulated;
  if (tabulated) {
    int w = r, wi = d2_min >= 0 ? isqrt(d2_min) : -1;
    for (int a = 0; a <= r; ++a) {
      while (w > 0 && w * w > r2i - a * a) --w;
      half_w[a] = static_cast<int16_t>(w);
      const int inner = d2_min - a * a;
      if (inner < 0) {
        wi = -1;
      } else {
        while (wi * wi > inner) --wi;
      }
      half_wi[a] = static_cast<int16_t>(wi);
    }
  }
  for (int cy = y0 >> kCellBits; cy <= (y1 >> kCellBits); ++cy) {
    const int ya = std::max(y0, cy << kCellBits), yb = std::min(y1, (cy << kCellBits) + 7);
    for (int cx = x0 >> kCellBits; cx <= (x1 >> kCellBits); ++cx) {
      const int base_x = cx << kCellBits;
      if (d2_min >= 0) {
        // A cell wholly inside the smaller disc was read by it (most of a wide ring's square).
        const int fx = std::max(std::abs(base_x - kx), std::abs(base_x + 7 - kx));
        const int fy =
            std::max(std::abs((cy << kCellBits) - ky), std::abs((cy << kCellBits) + 7 - ky));
        if (fx * fx + fy * fy <= d2_min) continue;
      }
      const Cell* c = cell(cx, cy);
      if (!c || !(c->levels & levels)) continue;
      const int xa = std::max(x0, base_x), xb = std::min(x1, base_x + 7);
      for (int y = ya; y <= yb; ++y) {
        const int row = (y & (kCellSide - 1)) << kCellBits;
        uint32_t bits = static_cast<uint32_t>(c->columns >> row) & 0xFFu;
        if (!bits) continue;
        const int dy = y - ky;
        const int rest = r2i - dy * dy;
        if (rest < 0) continue;
        // Columns of this row inside the disc: |dx| <= w.
        const int w = tabulated ? half_w[std::abs(dy)] : isqrt(rest);
        const int lo = std::max(xa, kx - w), hi = std::min(xb, kx + w);
        if (lo > hi) continue;
        bits &= rowBits(lo - base_x, hi - base_x);
        // Columns at d2 <= d2_min were read by the smaller disc: |dx| <= wi.
        const int inner = d2_min - dy * dy;
        if (inner >= 0) {
          const int wi = tabulated ? half_wi[std::abs(dy)] : isqrt(inner);
          const int ilo = std::max(lo, kx - wi), ihi = std::min(hi, kx + wi);
          if (ilo <= ihi) bits &= ~rowBits(ilo - base_x, ihi - base_x);
        }
        while (bits) {
          const int bx = __builtin_ctz(bits);
          bits &= bits - 1;
          const IndexedVoxel *b, *e;
          columnRange(*c, row | bx, kz_lo, kz_hi, b, e);
          if (b != e) f(base_x + bx - kx, dy, b, e);
        }
      }
    }
  }
}

template <typename F>
void VoxelIndex::forEachInColumn(int kx, int ky, int kz_lo, int kz_hi, F&& f) const {
  if (kz_hi < kz_lo) return;
  const Cell* c = cell(kx >> kCellBits, ky >> kCellBits);
  if (!c) return;
  const IndexedVoxel *b, *e;
  columnRange(*c, columnOf(kx, ky), kz_lo, kz_hi, b, e);
  for (; b != e; ++b) f(*b);
}

template <typename F>
void VoxelIndex::forEachInCell(int cx, int cy, int kz_lo, int kz_hi, F&& f) const {
  if (kz_hi < kz_lo) return;
  const Cell* c = cell(cx, cy);
  if (!c || !(c->levels & levelMask(kz_lo, kz_hi))) return;
  for (uint64_t bits = c->columns; bits; bits &= bits - 1) {
    const int col = __builtin_ctzll(bits);
    const IndexedVoxel *b, *e;
    columnRange(*c, col, kz_lo, kz_hi, b, e);
    for (; b != e; ++b) f(*b);
  }
}

template <typename F>
void VoxelIndex::forEach(F&& f) const {
  std::vector<uint32_t> keys;
  keys.reserve(cells_.size());
  cells_.forEach([&](int cx, int cy, const Cell&) { keys.push_back(cellKey(cx, cy)); });
  std::sort(keys.begin(), keys.end(), [](uint32_t a, uint32_t b) {
    const uint32_t ay = a & 0xFFFF, by = b & 0xFFFF;
    return ay != by ? ay < by : (a >> 16) < (b >> 16);
  });
  for (uint32_t k : keys) {
    for (const IndexedVoxel& v :
         cell(static_cast<int>(k >> 16), static_cast<int>(k & 0xFFFF))->voxels)
      f(v);
  }
}

}  // namespace octotrav
