#include "octree_trav/FreeSpaceCaster.h"

namespace octotrav {

namespace {
// Inverse of spreadBits16 for the low bits of an in-block Morton index.
uint32_t compactBits(uint64_t x) {
  x &= 0x249249249249ull;
  x = (x | (x >> 2)) & 0x0C30C30C30C3ull;
  x = (x | (x >> 4)) & 0x00F00F00F00Full;
  x = (x | (x >> 8)) & 0x0000FF0000FFull;
  x = (x | (x >> 16)) & 0xFFFFull;
  return static_cast<uint32_t>(x);
}

// Blocks of the box table at most: the table is cleared per scan, so it must stay small.
constexpr std::size_t kMaxTableEntries = std::size_t{1} << 21;
}  // namespace

FreeSpaceCaster::FreeSpaceCaster(double resolution, int key_to_coord_offset)
    : res_(resolution), offset_(key_to_coord_offset) {}

void FreeSpaceCaster::begin(const octomap::OcTreeKey& lo, const octomap::OcTreeKey& hi) {
  shift_ = 3;
  for (;;) {
    std::size_t n = 1;
    for (int i = 0; i < 3; ++i) {
      lo_[i] = uint32_t{lo[i]} >> shift_;
      dims_[i] = (uint32_t{hi[i]} >> shift_) - lo_[i] + 1;
      n *= dims_[i];
    }
    if (n <= kMaxTableEntries || shift_ >= 10) {
      table_.assign(n, 0u);
      break;
    }
    ++shift_;
  }
  const std::size_t bits = std::size_t{1} << (3 * shift_);
  words_per_bitset_ = std::max<std::size_t>(1, bits / 64);
  blocks_.clear();
  words_.clear();
  surface_.clear();
  crossings_ = 0;
}

uint64_t* FreeSpaceCaster::blockWords(uint32_t bx, uint32_t by, uint32_t bz) {
  if (bx < lo_[0] || by < lo_[1] || bz < lo_[2]) return nullptr;
  const uint32_t x = bx - lo_[0], y = by - lo_[1], z = bz - lo_[2];
  if (x >= dims_[0] || y >= dims_[1] || z >= dims_[2]) return nullptr;
  uint32_t& slot = table_[(std::size_t{z} * dims_[1] + y) * dims_[0] + x];
  if (slot == 0) {
    blocks_.push_back(Block{bx, by, bz, words_.size()});
    words_.resize(words_.size() + 2 * words_per_bitset_, 0);
    slot = static_cast<uint32_t>(blocks_.size());
  }
  return words_.data() + blocks_[slot - 1].offset;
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
        u.key =
            octomap::OcTreeKey(static_cast<uint16_t>((b.bx << shift_) | compactBits(local)),
                               static_cast<uint16_t>((b.by << shift_) | compactBits(local >> 1)),
                               static_cast<uint16_t>((b.bz << shift_) | compactBits(local >> 2)));
        out.push_back(u);
      }
    }
  }
}

}  // namespace octotrav
