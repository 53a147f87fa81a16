#include "octree_trav/FreeSpaceCaster.h"

#include <algorithm>
#include <array>

#include "octree_trav/ParallelFor.h"
#include "octree_trav/PassOverRule.h"
#include "octree_trav/insertion/ClampedFreeMask.h"

namespace octotrav {

namespace {
// The ray parameter's fixed point: 2^32 units per metre, capped far beyond any ray (an axis the
// ray does not move along, or barely) so that steps never overflow.
constexpr double kFixedPerMetre = 4294967296.0;
constexpr double kFixedCap = 1e8;  // [m]
// Blocks of the box table at most: the table is cleared per scan, so it must stay small.
constexpr std::size_t kMaxTableEntries = std::size_t{1} << 21;
}  // namespace

FreeSpaceCaster::FreeSpaceCaster(double resolution, int key_to_coord_offset)
    : res_(resolution), offset_(key_to_coord_offset) {}

void FreeSpaceCaster::begin(const octomap::OcTreeKey& lo, const octomap::OcTreeKey& hi,
                            SurfaceSource surfaces) {
  // Only the slots of the last scan's blocks are non-zero: clear those, not the whole table.
  for (const Block& b : blocks_) {
    table_[(std::size_t{b.bz - lo_[2]} * dims_[1] + (b.by - lo_[1])) * dims_[0] + (b.bx - lo_[0])] =
        0;
  }
  shift_ = 3;
  std::size_t n = 1;
  for (;;) {
    n = 1;
    for (int i = 0; i < 3; ++i) {
      lo_[i] = uint32_t{lo[i]} >> shift_;
      dims_[i] = (uint32_t{hi[i]} >> shift_) - lo_[i] + 1;
      n *= dims_[i];
    }
    if (n <= kMaxTableEntries || shift_ >= 10) break;
    ++shift_;
  }
  if (table_.size() < n) table_.resize(n, 0u);
  const std::size_t edge = std::size_t{1} << shift_;
  if (spread_.size() != edge) {
    spread_.resize(edge);
    for (std::size_t i = 0; i < edge; ++i) {
      spread_[i] = static_cast<uint32_t>(spreadBits16(static_cast<uint32_t>(i)));
    }
  }
  words_per_bitset_ = std::max<std::size_t>(1, (edge * edge * edge) / 64);
  blocks_.clear();
  words_.clear();
  rank_.clear();
  surface_z_.clear();
  surfaces_ = std::move(surfaces);
  crossings_ = 0;
}

uint32_t FreeSpaceCaster::blockSlot(uint32_t bx, uint32_t by, uint32_t bz, bool fill) {
  if (bx < lo_[0] || by < lo_[1] || bz < lo_[2]) return 0;
  const uint32_t x = bx - lo_[0], y = by - lo_[1], z = bz - lo_[2];
  if (x >= dims_[0] || y >= dims_[1] || z >= dims_[2]) return 0;
  uint32_t& slot = table_[(std::size_t{z} * dims_[1] + y) * dims_[0] + x];
  if (slot != 0) return slot;
  const Block b{bx, by, bz, words_.size(), surface_z_.size()};
  words_.resize(words_.size() + 2 * words_per_bitset_, 0);
  rank_.resize(rank_.size() + words_per_bitset_, 0);
  if (fill && surfaces_) {
    const uint32_t mask = (1u << shift_) - 1u;
    const octomap::OcTreeKey lo(static_cast<uint16_t>(bx << shift_),
                                static_cast<uint16_t>(by << shift_),
                                static_cast<uint16_t>(bz << shift_));
    const octomap::OcTreeKey hi(static_cast<uint16_t>(lo[0] + mask),
                                static_cast<uint16_t>(lo[1] + mask),
                                static_cast<uint16_t>(lo[2] + mask));
    scratch_.clear();
    surfaces_(lo, hi, scratch_);
    // The surfaces' bits, then their heights straight to their rank among the bits (no sort:
    // a block's surfaces come column by column, not in bit order). A voxel given twice: the
    // first counts.
    uint64_t* cand = words_.data() + b.offset;
    scratch_bits_.clear();
    for (const SurfaceVoxel& s : scratch_) {
      if ((uint32_t{s.key[0]} >> shift_) != bx || (uint32_t{s.key[1]} >> shift_) != by ||
          (uint32_t{s.key[2]} >> shift_) != bz) {
        continue;
      }
      const uint32_t bit = spread_[s.key[0] & mask] | (spread_[s.key[1] & mask] << 1) |
                           (spread_[s.key[2] & mask] << 2);
      const uint64_t m = uint64_t{1} << (bit & 63);
      if (cand[bit >> 6] & m) continue;
      cand[bit >> 6] |= m;
      scratch_bits_.emplace_back(bit, s.z);
    }
    uint32_t* rank = rank_.data() + blocks_.size() * words_per_bitset_;
    uint32_t r = 0;
    for (std::size_t w = 0; w < words_per_bitset_; ++w) {
      rank[w] = r;
      r += static_cast<uint32_t>(__builtin_popcountll(cand[w]));
    }
    surface_z_.resize(b.surfaces + r);
    float* zs = surface_z_.data() + b.surfaces;
    for (const auto& [bit, z] : scratch_bits_) {
      const uint64_t below = cand[bit >> 6] & ((uint64_t{1} << (bit & 63)) - 1);
      zs[rank[bit >> 6] + static_cast<uint32_t>(__builtin_popcountll(below))] = z;
    }
  }
  blocks_.push_back(b);
  slot = static_cast<uint32_t>(blocks_.size());
  return slot;
}

FreeSpaceCaster::BlockView FreeSpaceCaster::blockAt(std::size_t table_index, uint32_t bx,
                                                    uint32_t by, uint32_t bz) {
  uint32_t slot = table_[table_index];
  if (slot == 0) slot = blockSlot(bx, by, bz, true);
  const std::size_t b = slot - 1;
  uint64_t* cand = words_.data() + 2 * b * words_per_bitset_;
  return BlockView{cand, cand + words_per_bitset_, rank_.data() + b * words_per_bitset_,
                   surface_z_.data() + blocks_[b].surfaces};
}

void FreeSpaceCaster::cast(const octomap::point3d& origin, const octomap::point3d& end) {
  const double o[3] = {origin.x(), origin.y(), origin.z()};
  const double d[3] = {double(end.x()) - o[0], double(end.y()) - o[1], double(end.z()) - o[2]};
  const double len2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const double length = std::sqrt(len2);
  int key[3] = {keyOf(o[0]), keyOf(o[1]), keyOf(o[2])};
  const int end_key[3] = {keyOf(end.x()), keyOf(end.y()), keyOf(end.z())};
  if (key[0] == end_key[0] && key[1] == end_key[1] && key[2] == end_key[2]) return;
  if (!(length > 0)) return;

  // The ray parameter t [m along the ray] in fixed point (2^-32 m): the walk's critical path
  // is the choice of the nearest border and the step of its t, one to two cycles each in
  // integers held in registers, against a floating-point add and a store-to-load round trip
  // per step through an array indexed by axis. The rounding (below 1e-7 m over a 30 m ray)
  // only matters where a ray passes that close to a voxel edge.
  int step[3];
  int64_t t_max[3], t_delta[3];
  const auto fixed = [](double t) {
    return t < kFixedCap ? static_cast<int64_t>(std::llround(t * kFixedPerMetre))
                         : static_cast<int64_t>(kFixedCap * kFixedPerMetre);
  };
  for (int i = 0; i < 3; ++i) {
    const double u = d[i] / length;
    step[i] = u > 0 ? 1 : (u < 0 ? -1 : 0);
    if (step[i] != 0) {
      const double border = coord(key[i]) + step[i] * 0.5 * res_;
      t_max[i] = fixed((border - o[i]) / u);
      t_delta[i] = fixed(res_ / std::abs(u));
    } else {
      t_max[i] = t_delta[i] = fixed(kFixedCap);
    }
  }
  const int64_t length_fixed = fixed(length);
  int64_t tx = t_max[0], ty = t_max[1], tz = t_max[2];
  const int64_t dtx = t_delta[0], dty = t_delta[1], dtz = t_delta[2];
  const int mask = static_cast<int>((1u << shift_) - 1u);
  const uint32_t* spread = spread_.data();
  // The voxel's bit in its block, kept up to date step by step: a step adds +-1 to one axis's
  // interleaved bits (x + 1 is (x - axis_bits) & axis_bits, x - 1 is (x - 1) & axis_bits),
  // wrapping to the next block's bit as the key wraps. The key itself is derived from the bit
  // and the block where needed (rarely), so that the loop's state fits the registers.
  uint32_t axis_bits[3], decrement[3], wrap_bits[3];
  for (int i = 0; i < 3; ++i) {
    axis_bits[i] = spread[mask] << i;
    decrement[i] = step[i] > 0 ? axis_bits[i] : (1u << i);
    wrap_bits[i] = step[i] > 0 ? 0u : axis_bits[i];
  }
  uint32_t bit =
      spread[key[0] & mask] | (spread[key[1] & mask] << 1) | (spread[key[2] & mask] << 2);
  // The block: its number in the box table, found from the last one's by a stride per axis.
  // Each axis moves one way only, so a ray that leaves the box never comes back to it.
  const std::ptrdiff_t stride[3] = {step[0], step[1] * static_cast<std::ptrdiff_t>(dims_[0]),
                                    step[2] * static_cast<std::ptrdiff_t>(dims_[0]) * dims_[1]};
  int rel[3];
  for (int i = 0; i < 3; ++i) rel[i] = (key[i] >> shift_) - static_cast<int>(lo_[i]);
  bool inside = true;
  for (int i = 0; i < 3; ++i) inside = inside && rel[i] >= 0 && rel[i] < static_cast<int>(dims_[i]);
  std::size_t table_index =
      inside ? (std::size_t(rel[2]) * dims_[1] + std::size_t(rel[1])) * dims_[0] + rel[0] : 0;
  const auto keyAt = [&](int a) {
    return static_cast<int>(((static_cast<uint32_t>(rel[a]) + lo_[a]) << shift_) |
                            compactBits16(bit >> a));
  };
  BlockView blk{};
  if (inside) {
    blk = blockAt(table_index, static_cast<uint32_t>(key[0] >> shift_),
                  static_cast<uint32_t>(key[1] >> shift_), static_cast<uint32_t>(key[2] >> shift_));
  }
  // The end key is reached after exactly this many steps, or never (an axis overshot it).
  const long steps_to_end =
      std::abs(end_key[0] - key[0]) + std::abs(end_key[1] - key[1]) + std::abs(end_key[2] - key[2]);
  long to_end = steps_to_end;
  // The axis of the nearest border (ties to the lowest axis) and its t, chosen without
  // branches, which the rays' directions would make hard to predict.
  int dim = 0;
  int64_t t_near = 0;
  const auto nearest = [&] {
    const bool y = ty < tx;
    const int64_t t_xy = y ? ty : tx;
    const bool z = tz < t_xy;
    dim = z ? 2 : (y ? 1 : 0);
    t_near = z ? tz : t_xy;
  };
  nearest();
  for (;;) {
    // Visit key.
    if (inside) {
      const std::size_t w = bit >> 6;
      const uint64_t m = uint64_t{1} << (bit & 63);
      // Most voxels hold no surface: freed with no test of whether they were already (near the
      // sensor most are, far from it few: a branch on it is mispredicted often).
      if (!(blk.cand[w] & m)) {
        blk.freed[w] |= m;
      } else if (!(blk.freed[w] & m)) {
        const float z_surface = blk.zs[blk.rank[w] + __builtin_popcountll(blk.cand[w] & (m - 1))];
        const double c[3] = {coord(keyAt(0)), coord(keyAt(1)), coord(keyAt(2))};
        const double t = std::clamp(
            ((c[0] - o[0]) * d[0] + (c[1] - o[1]) * d[1] + (c[2] - o[2]) * d[2]) / len2, 0.0, 1.0);
        if (!passesOver(o[2] + t * d[2], z_surface, res_)) blk.freed[w] |= m;
      }
    }
    // Step to the next voxel.
    tx += dim == 0 ? dtx : 0;
    ty += dim == 1 ? dty : 0;
    tz += dim == 2 ? dtz : 0;
    const uint32_t moved = ((bit & axis_bits[dim]) - decrement[dim]) & axis_bits[dim];
    bit = (bit & ~axis_bits[dim]) | moved;
    if (moved == wrap_bits[dim] && inside) {
      rel[dim] += step[dim];
      if (rel[dim] < 0 || rel[dim] >= static_cast<int>(dims_[dim])) {
        inside = false;
      } else {
        table_index += stride[dim];
        blk =
            blockAt(table_index, static_cast<uint32_t>(rel[0]) + lo_[0],
                    static_cast<uint32_t>(rel[1]) + lo_[1], static_cast<uint32_t>(rel[2]) + lo_[2]);
      }
    }
    // Outside the box the key is not the end's (the box holds every end).
    if (--to_end == 0 && inside && keyAt(0) == end_key[0] && keyAt(1) == end_key[1] &&
        keyAt(2) == end_key[2]) {
      break;
    }
    // The next step's axis: its border is the nearest, past the end the ray is done.
    nearest();
    if (t_near > length_fixed) break;
  }
  // One visit per step.
  crossings_ += static_cast<std::size_t>(steps_to_end - to_end);
}

void FreeSpaceCaster::mergeFrom(const FreeSpaceCaster& other) {
  for (const Block& ob : other.blocks_) {
    const uint64_t* src = other.words_.data() + ob.offset + other.words_per_bitset_;
    bool any = false;
    for (std::size_t w = 0; w < words_per_bitset_ && !any; ++w) any = src[w] != 0;
    if (!any) continue;
    const uint32_t slot = blockSlot(ob.bx, ob.by, ob.bz, false);
    if (slot == 0) continue;
    uint64_t* dst = words_.data() + blocks_[slot - 1].offset + words_per_bitset_;
    for (std::size_t w = 0; w < words_per_bitset_; ++w) dst[w] |= src[w];
  }
  crossings_ += other.crossings_;
}

std::size_t FreeSpaceCaster::dropMarked(const ClampedFreeMask& known) {
  if (shift_ != 3) return 0;
  std::size_t dropped = 0;
  for (const Block& b : blocks_) {
    const ClampedFreeMask::Block* m = known.find(mortonOf(b.bx, b.by, b.bz));
    if (!m) continue;
    uint64_t* freed = words_.data() + b.offset + words_per_bitset_;
    for (std::size_t w = 0; w < 8; ++w) {
      dropped += static_cast<std::size_t>(__builtin_popcountll(freed[w] & (*m)[w]));
      freed[w] &= ~(*m)[w];
    }
  }
  return dropped;
}

std::size_t FreeSpaceCaster::freedIn(const Block& b) const {
  const uint64_t* freed = words_.data() + b.offset + words_per_bitset_;
  std::size_t n = 0;
  for (std::size_t w = 0; w < words_per_bitset_; ++w) {
    n += static_cast<std::size_t>(__builtin_popcountll(freed[w]));
  }
  return n;
}

std::vector<std::pair<uint64_t, std::size_t>> FreeSpaceCaster::blockOrder() const {
  std::vector<std::pair<uint64_t, std::size_t>> order;
  order.reserve(blocks_.size());
  for (std::size_t i = 0; i < blocks_.size(); ++i) {
    order.emplace_back(mortonOf(blocks_[i].bx, blocks_[i].by, blocks_[i].bz), i);
  }
  std::sort(order.begin(), order.end());
  return order;
}

void FreeSpaceCaster::collect(std::vector<KeyUpdate>& out) const {
  const auto order = blockOrder();
  forEachFreed(order, 0, order.size(), [&out](const KeyUpdate& u) { out.push_back(u); });
}

std::size_t FreeSpaceCaster::collectInto(const std::vector<KeyUpdate>& hits,
                                         std::vector<KeyUpdate>& out, unsigned threads) const {
  const auto order = blockOrder();
  std::vector<std::size_t> freed(order.size());
  std::size_t total = 0;
  for (std::size_t i = 0; i < order.size(); ++i)
    total += freed[i] = freedIn(blocks_[order[i].second]);
  // Runs of blocks with about equal shares of the freed voxels; each run's hits are those from
  // its first block's code on (a block's voxels share its code's high bits).
  constexpr std::size_t kMinPerThread = 8192;
  const std::size_t n_runs = std::max<std::size_t>(
      1, std::min<std::size_t>({threads, order.size(), (total + hits.size()) / kMinPerThread}));
  std::vector<std::size_t> cut(n_runs + 1, order.size()), hit_cut(n_runs + 1, hits.size());
  cut[0] = hit_cut[0] = 0;
  const unsigned s3 = 3 * shift_;
  for (std::size_t r = 1, b = 0, sum = 0; r < n_runs; ++r) {
    while (b < order.size() && sum < total * r / n_runs) sum += freed[b++];
    cut[r] = b;
    const uint64_t first = b < order.size() ? order[b].first << s3 : ~uint64_t{0};
    hit_cut[r] = static_cast<std::size_t>(
        std::lower_bound(hits.begin(), hits.end(), first,
                         [](const KeyUpdate& h, uint64_t code) { return h.morton < code; }) -
        hits.begin());
  }
  // Each run writes from where the runs before it end: their hits and freed voxels, less the
  // hits that were also freed (a look-up per hit, mostly cache misses: on the threads too). One
  // run alone writes from the start, into room for all of them.
  std::vector<std::size_t> at(n_runs + 1, 0), kept_hits(n_runs, 0);
  if (n_runs == 1) {
    at[1] = total + hits.size();
  } else {
    parallelFor(
        n_runs, threads,
        [&](std::size_t r) {
          std::size_t n = 0;
          for (std::size_t h = hit_cut[r]; h < hit_cut[r + 1]; ++h) n += !isFreed(hits[h].key);
          kept_hits[r] = n;
        },
        1);
    for (std::size_t r = 0, b = 0; r < n_runs; ++r) {
      std::size_t n = kept_hits[r];
      for (; b < cut[r + 1]; ++b) n += freed[b];
      at[r + 1] = at[r] + n;
    }
  }
  // With room to spare: growing to the exact size reallocated it (fresh pages to fault in)
  // whenever a scan was a little larger than the largest so far. Emptied first, so that what it
  // held is not copied over.
  if (out.size() < at[n_runs]) {
    out.clear();
    out.resize(at[n_runs] + at[n_runs] / 2);
  }
  std::size_t wrote_alone = 0;
  parallelFor(
      n_runs, threads,
      [&](std::size_t r) {
        KeyUpdate* const begin = out.data() + at[r];
        KeyUpdate* o = begin;
        std::size_t h = hit_cut[r];
        const std::size_t h_end = hit_cut[r + 1];
        forEachFreed(order, cut[r], cut[r + 1], [&](const KeyUpdate& m) {
          while (h < h_end && hits[h].morton < m.morton) *o++ = hits[h++];
          if (h < h_end && hits[h].morton == m.morton) return;
          *o++ = m;
        });
        while (h < h_end) *o++ = hits[h++];
        if (n_runs == 1) wrote_alone = static_cast<std::size_t>(o - begin);
      },
      1);
  return n_runs == 1 ? wrote_alone : at[n_runs];
}

bool FreeSpaceCaster::isFreed(const octomap::OcTreeKey& key) const {
  const uint32_t bx = uint32_t{key[0]} >> shift_, by = uint32_t{key[1]} >> shift_,
                 bz = uint32_t{key[2]} >> shift_;
  if (bx < lo_[0] || by < lo_[1] || bz < lo_[2]) return false;
  const uint32_t x = bx - lo_[0], y = by - lo_[1], z = bz - lo_[2];
  if (x >= dims_[0] || y >= dims_[1] || z >= dims_[2]) return false;
  const uint32_t slot = table_[(std::size_t{z} * dims_[1] + y) * dims_[0] + x];
  if (slot == 0) return false;
  const uint32_t mask = (1u << shift_) - 1u;
  const uint32_t bit =
      spread_[key[0] & mask] | (spread_[key[1] & mask] << 1) | (spread_[key[2] & mask] << 2);
  const uint64_t* freed = words_.data() + blocks_[slot - 1].offset + words_per_bitset_;
  return (freed[bit >> 6] >> (bit & 63)) & 1u;
}

template <typename F>
void FreeSpaceCaster::forEachFreed(const std::vector<std::pair<uint64_t, std::size_t>>& order,
                                   std::size_t b0, std::size_t b1, F&& f) const {
  // A bit's key from its word's and its 6 low bits' shares (disjoint bits of each axis):
  // a table look-up per bit instead of un-interleaving the whole code.
  static const std::array<std::array<uint8_t, 3>, 64> kLow = [] {
    std::array<std::array<uint8_t, 3>, 64> t{};
    for (uint32_t b = 0; b < 64; ++b) {
      for (unsigned a = 0; a < 3; ++a) t[b][a] = static_cast<uint8_t>(compactBits16(b >> a));
    }
    return t;
  }();
  const unsigned s3 = 3 * shift_;
  for (std::size_t k = b0; k < b1; ++k) {
    const auto& [block_code, i] = order[k];
    const Block& b = blocks_[i];
    const uint64_t* freed = words_.data() + b.offset + words_per_bitset_;
    const uint32_t block_key[3] = {b.bx << shift_, b.by << shift_, b.bz << shift_};
    for (std::size_t w = 0; w < words_per_bitset_; ++w) {
      uint64_t bits = freed[w];
      if (!bits) continue;
      const uint64_t word_code = (block_code << s3) | (uint64_t{w} << 6);
      uint32_t word_key[3];
      for (unsigned a = 0; a < 3; ++a) {
        word_key[a] = block_key[a] | (compactBits16(uint64_t{w} >> a) << 2);
      }
      while (bits) {
        const unsigned bit = static_cast<unsigned>(__builtin_ctzll(bits));
        bits &= bits - 1;
        KeyUpdate u;
        u.morton = word_code | bit;
        u.key = octomap::OcTreeKey(static_cast<uint16_t>(word_key[0] | kLow[bit][0]),
                                   static_cast<uint16_t>(word_key[1] | kLow[bit][1]),
                                   static_cast<uint16_t>(word_key[2] | kLow[bit][2]));
        f(u);
      }
    }
  }
}

}  // namespace octotrav
