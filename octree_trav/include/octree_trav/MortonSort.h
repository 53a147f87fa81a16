#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace octotrav {

/// Sorts (48-bit Morton code, payload) pairs by code, stably: equal codes keep their order, so
/// for pairs pushed in payload order the result is the order std::sort gives the pairs. A radix
/// sort, byte by byte, skipping the bytes all codes share (a scan's codes differ only in their
/// low bits): a few linear passes instead of a comparison sort. `tmp` is scratch.
inline void sortByMorton(std::vector<std::pair<uint64_t, uint32_t>>& v,
                         std::vector<std::pair<uint64_t, uint32_t>>& tmp) {
  if (v.size() < 2) return;
  uint64_t all_or = 0, all_and = ~uint64_t{0};
  for (const auto& e : v) {
    all_or |= e.first;
    all_and &= e.first;
  }
  const uint64_t varying = all_or & ~all_and;
  tmp.resize(v.size());
  for (unsigned byte = 0; byte < 8; ++byte) {
    const unsigned shift = 8 * byte;
    if (((varying >> shift) & 0xFFu) == 0) continue;
    std::array<std::size_t, 256> count{};
    for (const auto& e : v) ++count[(e.first >> shift) & 0xFFu];
    std::size_t sum = 0;
    for (std::size_t& c : count) {
      const std::size_t n = c;
      c = sum;
      sum += n;
    }
    for (const auto& e : v) tmp[count[(e.first >> shift) & 0xFFu]++] = e;
    v.swap(tmp);
  }
}

}  // namespace octotrav
