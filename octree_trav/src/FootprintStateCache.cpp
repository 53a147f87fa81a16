#include "octree_trav/FootprintStateCache.h"

#include <algorithm>

#include "octree_trav/HugePages.h"

namespace octotrav {

namespace {
constexpr std::size_t kFirstTable = 1 << 12;
}

FootprintStateCache::FootprintStateCache(std::size_t max_states) : max_states_(max_states) {}

uint32_t FootprintStateCache::find(uint64_t key) const {
  if (keys_.empty()) return kNone;
  const std::size_t mask = keys_.size() - 1;
  for (std::size_t i = home(key);; i = (i + 1) & mask) {
    const uint64_t k = keys_[i];
    if (k == key + 1) return slots_[i];
    if (k == 0) return kNone;
  }
}

uint32_t FootprintStateCache::insert(uint64_t key) {
  // At most half full: probes stay short.
  if (2 * (states_.size() + 1) > keys_.size()) {
    rehash(keys_.empty() ? kFirstTable : 2 * keys_.size());
  }
  const std::size_t mask = keys_.size() - 1;
  std::size_t i = home(key);
  while (keys_[i] != 0) i = (i + 1) & mask;
  keys_[i] = key + 1;
  slots_[i] = static_cast<uint32_t>(states_.size());
  states_.emplace_back();
  return slots_[i];
}

void FootprintStateCache::rehash(std::size_t table_size) {
  std::vector<uint64_t> keys(table_size, 0);
  std::vector<uint32_t> slots(table_size, 0);
  int bits = 0;
  while ((std::size_t{1} << bits) < table_size) ++bits;
  shift_ = 64 - bits;
  const std::size_t mask = table_size - 1;
  for (std::size_t j = 0; j < keys_.size(); ++j) {
    if (keys_[j] == 0) continue;
    std::size_t i = home(keys_[j] - 1);
    while (keys[i] != 0) i = (i + 1) & mask;
    keys[i] = keys_[j];
    slots[i] = slots_[j];
  }
  keys_.swap(keys);
  slots_.swap(slots);
  // Once, for all it may hold: a footprint's discs make moving one more than a copy, and
  // address space not yet written costs nothing.
  if (states_.capacity() < max_states_) {
    states_.reserve(max_states_);
    adviseHugePages(states_.data(), states_.capacity() * sizeof(FootprintState));
  }
}

void FootprintStateCache::clear() {
  keys_.clear();
  keys_.shrink_to_fit();
  slots_.clear();
  slots_.shrink_to_fit();
  states_.clear();
  states_.shrink_to_fit();
  grown_capacity_ = 0;
  shift_ = 64;
}

void FootprintStateCache::setMaxStates(std::size_t max_states) {
  max_states_ = max_states;
  if (states_.size() > max_states_) clear();
}

void FootprintStateCache::retainOnly(const std::vector<uint64_t>& keys) {
  // The kept footprints move down in place, in slot order (a slot never moves up, so none is
  // overwritten before it has moved): no copy of them, and the memory stays for the next ones.
  std::vector<std::pair<uint32_t, uint64_t>> kept;  // slot, key
  kept.reserve(keys.size());
  for (uint64_t k : keys) {
    const uint32_t slot = find(k);
    if (slot != kNone) kept.emplace_back(slot, k);
  }
  std::sort(kept.begin(), kept.end());
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());  // a key given twice
  std::fill(keys_.begin(), keys_.end(), uint64_t{0});
  const std::size_t mask = keys_.size() - 1;
  grown_capacity_ = 0;
  for (std::size_t j = 0; j < kept.size(); ++j) {
    const auto [slot, key] = kept[j];
    if (slot != j) states_[j] = std::move(states_[slot]);
    grown_capacity_ += static_cast<std::ptrdiff_t>(states_[j].grown.capacity());
    std::size_t i = home(key);
    while (keys_[i] != 0) i = (i + 1) & mask;
    keys_[i] = key + 1;
    slots_[i] = static_cast<uint32_t>(j);
  }
  states_.resize(kept.size());
}

std::size_t FootprintStateCache::memoryBytes() const {
  // The footprints held, not the capacity reserved for the cap: pages not yet written are not
  // memory the process holds.
  return keys_.capacity() * sizeof(uint64_t) + slots_.capacity() * sizeof(uint32_t) +
         states_.size() * sizeof(FootprintState) +
         static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, grown_capacity_)) *
             sizeof(FootprintState::Level);
}

void FootprintStateCache::set(uint32_t slot, const FootprintState& s) {
  FootprintState& to = states_[slot];
  const std::size_t before = to.grown.capacity();
  to = s;
  grown_capacity_ +=
      static_cast<std::ptrdiff_t>(to.grown.capacity()) - static_cast<std::ptrdiff_t>(before);
}

}  // namespace octotrav
