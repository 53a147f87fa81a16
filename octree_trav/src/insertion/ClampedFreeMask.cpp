#include "octree_trav/insertion/ClampedFreeMask.h"

namespace octotrav {

void ClampedFreeMask::clear() {
  slots_.clear();
  blocks_.clear();
  mask_ = 0;
}

ClampedFreeMask::Block& ClampedFreeMask::findOrCreate(uint64_t block_code) {
  // At most half full.
  if (2 * (blocks_.size() + 1) > slots_.size()) grow();
  for (std::size_t i = hash(block_code) & mask_;; i = (i + 1) & mask_) {
    Slot& s = slots_[i];
    if (s.code == block_code + 1) return blocks_[s.block];
    if (s.code == 0) {
      s.code = block_code + 1;
      s.block = blocks_.size();
      blocks_.push_back(Block{});
      return blocks_.back();
    }
  }
}

void ClampedFreeMask::grow() {
  const std::size_t n = slots_.empty() ? 1024 : 2 * slots_.size();
  std::vector<Slot> old = std::move(slots_);
  slots_.assign(n, Slot{});
  mask_ = n - 1;
  for (const Slot& s : old) {
    if (s.code == 0) continue;
    std::size_t i = hash(s.code - 1) & mask_;
    while (slots_[i].code != 0) i = (i + 1) & mask_;
    slots_[i] = s;
  }
}

}  // namespace octotrav
