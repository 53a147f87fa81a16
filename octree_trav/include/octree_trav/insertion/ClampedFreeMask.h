#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace octotrav {

/// The leaves a scan's miss would leave as they are: a bit per voxel, in blocks of 8^3 voxels
/// aligned in key space (the blocks of FreeSpaceCaster, bits in the same Morton order), for the
/// voxels whose leaf a batch left at the clamping minimum. A miss there neither changes the
/// leaf nor is reported, and the leaf's parent was finished after it, so the miss can be left
/// out of the batch. A set bit is a promise about the tree: whoever writes a leaf by any other
/// path unsets the bits of its parent's eight leaves (unsetSiblings) or clears the whole mask,
/// through ScanInserter::onExternalWrite, the mask's owner.
/// It is not part of the tree's memoryUsage(): 64 bytes a block.
class ClampedFreeMask {
 public:
  static constexpr unsigned kBlockBits = 9;  ///< Morton bits inside a block (8^3 voxels)
  using Block = std::array<uint64_t, 8>;

  /// The block of Morton codes [code << 9, (code + 1) << 9), or null.
  const Block* find(uint64_t block_code) const {
    const std::size_t i = indexOf(block_code);
    return i == kNone ? nullptr : &blocks_[i];
  }
  /// Marks the voxel of this Morton code.
  void set(uint64_t morton) {
    Block& b = findOrCreate(morton >> kBlockBits);
    const unsigned bit = static_cast<unsigned>(morton & 511u);
    b[bit >> 6] |= uint64_t{1} << (bit & 63);
  }
  /// Unmarks the voxel of this Morton code.
  void unset(uint64_t morton) { andNot(morton, uint64_t{1} << (morton & 63)); }
  /// Unmarks the eight voxels that share the parent of this Morton code's voxel.
  void unsetSiblings(uint64_t morton) { andNot(morton, uint64_t{0xFF} << (morton & 56)); }
  void clear();
  std::size_t blocks() const { return blocks_.size(); }

 private:
  struct Slot {
    uint64_t code = 0;  ///< block code + 1; 0: empty
    std::size_t block = 0;
  };
  static std::size_t hash(uint64_t code) {
    return static_cast<std::size_t>((code * 0x9E3779B97F4A7C15ull) >> 20);
  }
  static constexpr std::size_t kNone = ~std::size_t{0};
  // The block's place in blocks_, or kNone.
  std::size_t indexOf(uint64_t block_code) const {
    if (slots_.empty()) return kNone;
    for (std::size_t i = hash(block_code) & mask_;; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.code == block_code + 1) return s.block;
      if (s.code == 0) return kNone;
    }
  }
  void andNot(uint64_t morton, uint64_t bits) {
    const std::size_t i = indexOf(morton >> kBlockBits);
    if (i != kNone) blocks_[i][(morton & 511u) >> 6] &= ~bits;
  }
  Block& findOrCreate(uint64_t block_code);
  void grow();

  std::vector<Slot> slots_;
  std::vector<Block> blocks_;
  std::size_t mask_ = 0;
};

}  // namespace octotrav
