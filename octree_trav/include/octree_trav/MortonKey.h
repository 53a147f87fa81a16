#pragma once

// OcTreeKey.h is not self-contained: it needs these first.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>

namespace octotrav {

/// Morton code of an octree key: bit b of x, y and z land on bits 3b, 3b+1 and 3b+2, the order
/// OctoMap's computeChildIdx gives the children of a node. Sorting keys by it visits them
/// depth-first through the tree, so one descent can serve a whole batch of updates.
inline uint64_t spreadBits16(uint32_t v) {
  uint64_t x = v & 0xFFFFu;
  x = (x | (x << 16)) & 0x0000FF0000FFull;
  x = (x | (x << 8)) & 0x00F00F00F00Full;
  x = (x | (x << 4)) & 0x0C30C30C30C3ull;
  x = (x | (x << 2)) & 0x249249249249ull;
  return x;
}

inline uint64_t mortonOf(uint32_t kx, uint32_t ky, uint32_t kz) {
  return spreadBits16(kx) | (spreadBits16(ky) << 1) | (spreadBits16(kz) << 2);
}

inline uint64_t mortonOf(const octomap::OcTreeKey& k) { return mortonOf(k[0], k[1], k[2]); }

/// Inverse of spreadBits16: every third bit of x, from bit 0, packed.
inline uint32_t compactBits16(uint64_t x) {
  x &= 0x249249249249ull;
  x = (x | (x >> 2)) & 0x0C30C30C30C3ull;
  x = (x | (x >> 4)) & 0x00F00F00F00Full;
  x = (x | (x >> 8)) & 0x0000FF0000FFull;
  x = (x | (x >> 16)) & 0xFFFFull;
  return static_cast<uint32_t>(x);
}

/// The key with this Morton code.
inline octomap::OcTreeKey keyOfMorton(uint64_t code) {
  return octomap::OcTreeKey(static_cast<uint16_t>(compactBits16(code)),
                            static_cast<uint16_t>(compactBits16(code >> 1)),
                            static_cast<uint16_t>(compactBits16(code >> 2)));
}

/// The child index at tree depth `depth` (0: the root's children) of a key with this code.
inline unsigned mortonChildAt(uint64_t code, unsigned depth, unsigned tree_depth = 16) {
  return static_cast<unsigned>((code >> (3 * (tree_depth - 1 - depth))) & 7u);
}

}  // namespace octotrav
