#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "octree_trav/FootprintState.h"

namespace octotrav {

/// The footprints kept from the last estimates, by voxel key (packed into 48 bits): an open
/// addressing table, so that the update's threads look up their voxels at once while nothing is
/// inserted, and the inserts of the voxels first estimated come after, on one thread.
class FootprintStateCache {
 public:
  /// Holds at most max_states footprints: the update empties it when it is full (the voxels
  /// the robot left behind are not recomputed; the ones it is near are soon kept again).
  explicit FootprintStateCache(std::size_t max_states = std::size_t{1} << 17);

  static uint64_t packKey(uint16_t kx, uint16_t ky, uint16_t kz) {
    return (static_cast<uint64_t>(kx) << 32) | (static_cast<uint64_t>(ky) << 16) | kz;
  }
  static constexpr uint32_t kNone = 0xFFFFFFFFu;
  /// The slot of the footprint kept for key, or kNone. Safe from several threads while nothing
  /// is inserted.
  uint32_t find(uint64_t key) const;
  /// A slot for key (absent before), invalid until an estimate fills it. Slots stay until
  /// clear(); the reference from at() until the next insert().
  uint32_t insert(uint64_t key);
  FootprintState& at(uint32_t slot) { return states_[slot]; }
  /// Forgets every footprint and frees the memory.
  void clear();
  /// Forgets every footprint but those of `keys` (packed), keeping the memory for the next ones
  /// (an update that found the table full keeps the footprints it is about to fold into: the
  /// ones around the robot).
  void retainOnly(const std::vector<uint64_t>& keys);
  std::size_t size() const { return states_.size(); }
  /// The cap; a table holding more than a new cap is cleared.
  void setMaxStates(std::size_t max_states);
  std::size_t maxStates() const { return max_states_; }
  /// Whether `more` footprints fit without passing the cap.
  bool fits(std::size_t more) const { return states_.size() + more <= max_states_; }
  /// Bytes held (the table, the footprints and their grown discs; not the cap's reserve).
  std::size_t memoryBytes() const;
  /// Counts the grown discs' capacity (FootprintState::grown) that the footprints' owners
  /// added (or took away, negative), so that memoryBytes() need not read every footprint.
  void addGrownCapacity(std::ptrdiff_t levels) { grown_capacity_ += levels; }
  /// Copies a footprint into a slot, counting its grown discs.
  void set(uint32_t slot, const FootprintState& s);

 private:
  std::size_t home(uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_);
  }
  void rehash(std::size_t table_size);

  std::size_t max_states_;
  std::vector<uint64_t> keys_;   ///< key + 1; 0 is an empty slot
  std::vector<uint32_t> slots_;  ///< index into states_
  std::vector<FootprintState> states_;
  std::ptrdiff_t grown_capacity_ = 0;
  int shift_ = 64;
};

}  // namespace octotrav
