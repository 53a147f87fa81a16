#include "octree_trav/FreeSpaceCaster.h"

namespace octotrav {

namespace {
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
    scratch_bits_.clear();
    for (const SurfaceVoxel& s : scratch_) {
      if ((uint32_t{s.key[0]} >> shift_) != bx || (uint32_t{s.key[1]} >> shift_) != by ||
          (uint32_t{s.key[2]} >> shift_) != bz) {
        continue;
      }
      const uint32_t bit = spread_[s.key[0] & mask] | (spread_[s.key[1] & mask] << 1) |
                           (spread_[s.key[2] & mask] << 2);
      scratch_bits_.emplace_back(bit, s.z);
    }
    std::sort(scratch_bits_.begin(), scratch_bits_.end(),
              [](const auto& a, const auto& c) { return a.first < c.first; });
    uint64_t* cand = words_.data() + b.offset;
    for (const auto& [bit, zs] : scratch_bits_) {
      const uint64_t m = uint64_t{1} << (bit & 63);
      if (cand[bit >> 6] & m) continue;  // a voxel given twice: the first counts
      cand[bit >> 6] |= m;
      surface_z_.push_back(zs);
    }
    uint32_t* rank = rank_.data() + blocks_.size() * words_per_bitset_;
    uint32_t r = 0;
    for (std::size_t w = 0; w < words_per_bitset_; ++w) {
      rank[w] = r;
      r += static_cast<uint32_t>(__builtin_popcountll(cand[w]));
    }
  }
  blocks_.push_back(b);
  slot = static_cast<uint32_t>(blocks_.size());
  return slot;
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

  int step[3];
  double t_max[3], t_delta[3];
  for (int i = 0; i < 3; ++i) {
    const double u = d[i] / length;
    step[i] = u > 0 ? 1 : (u < 0 ? -1 : 0);
    if (step[i] != 0) {
      const double border = coord(key[i]) + step[i] * 0.5 * res_;
      t_max[i] = (border - o[i]) / u;
      t_delta[i] = res_ / std::abs(u);
    } else {
      t_max[i] = t_delta[i] = std::numeric_limits<double>::max();
    }
  }
  const double pass_margin = 0.25 * res_;
  const unsigned mask = (1u << shift_) - 1u;
  const uint32_t* spread = spread_.data();
  // A step enters another block only when the stepped coordinate wraps within its block.
  int wrap[3];
  for (int i = 0; i < 3; ++i) wrap[i] = step[i] > 0 ? 0 : static_cast<int>(mask);
  bool new_block = true;
  // The end key is reached after exactly this many steps, or never (an axis overshot it).
  long to_end =
      std::abs(end_key[0] - key[0]) + std::abs(end_key[1] - key[1]) + std::abs(end_key[2] - key[2]);
  uint64_t* cand = nullptr;
  uint64_t* freed = nullptr;
  const uint32_t* rank = nullptr;
  const float* zs = nullptr;
  std::size_t visits = 0;
  for (;;) {
    // Visit key.
    ++visits;
    const uint32_t k0 = static_cast<uint32_t>(key[0]), k1 = static_cast<uint32_t>(key[1]),
                   k2 = static_cast<uint32_t>(key[2]);
    if (new_block) {
      new_block = false;
      const uint32_t slot = blockSlot(k0 >> shift_, k1 >> shift_, k2 >> shift_, true);
      if (slot != 0) {
        const Block& b = blocks_[slot - 1];
        cand = words_.data() + b.offset;
        freed = cand + words_per_bitset_;
        rank = rank_.data() + (slot - 1) * words_per_bitset_;
        zs = surface_z_.data() + b.surfaces;
      } else {
        cand = nullptr;
      }
    }
    if (cand) {
      const uint32_t bit = spread[k0 & mask] | (spread[k1 & mask] << 1) | (spread[k2 & mask] << 2);
      const std::size_t w = bit >> 6;
      const uint64_t m = uint64_t{1} << (bit & 63);
      if (!(freed[w] & m)) {
        if (!(cand[w] & m)) {
          freed[w] |= m;
        } else {
          const float z_surface = zs[rank[w] + __builtin_popcountll(cand[w] & (m - 1))];
          const double c[3] = {coord(key[0]), coord(key[1]), coord(key[2])};
          const double t = std::clamp(
              ((c[0] - o[0]) * d[0] + (c[1] - o[1]) * d[1] + (c[2] - o[2]) * d[2]) / len2, 0.0,
              1.0);
          // Below the measured surface: evidence against it. Above: the ray passed over it.
          if (o[2] + t * d[2] < z_surface - pass_margin) freed[w] |= m;
        }
      }
    }
    // Step to the next voxel.
    int dim = 0;
    if (t_max[1] < t_max[dim]) dim = 1;
    if (t_max[2] < t_max[dim]) dim = 2;
    key[dim] += step[dim];
    t_max[dim] += t_delta[dim];
    new_block = (key[dim] & static_cast<int>(mask)) == wrap[dim];
    if (--to_end == 0 && key[0] == end_key[0] && key[1] == end_key[1] && key[2] == end_key[2]) {
      break;
    }
    if (std::min(std::min(t_max[0], t_max[1]), t_max[2]) > length) break;
  }
  crossings_ += visits;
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

void FreeSpaceCaster::collect(std::vector<KeyUpdate>& out) const {
  std::vector<std::pair<uint64_t, std::size_t>> order;
  order.reserve(blocks_.size());
  for (std::size_t i = 0; i < blocks_.size(); ++i) {
    order.emplace_back(mortonOf(blocks_[i].bx, blocks_[i].by, blocks_[i].bz), i);
  }
  std::sort(order.begin(), order.end());
  const unsigned s3 = 3 * shift_;
  for (const auto& [block_code, i] : order) {
    const Block& b = blocks_[i];
    const uint64_t* freed = words_.data() + b.offset + words_per_bitset_;
    for (std::size_t w = 0; w < words_per_bitset_; ++w) {
      uint64_t bits = freed[w];
      while (bits) {
        const unsigned bit = static_cast<unsigned>(__builtin_ctzll(bits));
        bits &= bits - 1;
        const uint64_t local = (uint64_t{w} << 6) | bit;
        KeyUpdate u;
        u.morton = (block_code << s3) | local;
        u.key = keyOfMorton(u.morton);
        out.push_back(u);
      }
    }
  }
}

}  // namespace octotrav
