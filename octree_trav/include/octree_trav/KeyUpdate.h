#pragma once

// OcTreeKey.h is not self-contained: it needs these first.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>

namespace octotrav {

/// One leaf update of a scan: a hit (with the endpoint heights that fell in the voxel) or a
/// miss. A batch holds each key once, sorted by its Morton code.
struct KeyUpdate {
  uint64_t morton = 0;
  octomap::OcTreeKey key;
  bool hit = false;           ///< (here, in the key's padding: 24 bytes, not 32)
  uint32_t sample_begin = 0;  ///< first endpoint height of a hit in the batch's height list
  uint32_t sample_count = 0;  ///< 0 for a miss
};
static_assert(sizeof(KeyUpdate) == 24, "a scan's batch holds hundreds of thousands of these");

}  // namespace octotrav
