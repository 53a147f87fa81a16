#pragma once

#include <cstddef>

namespace octotrav {

/// Fixed-size blocks for TravOcTreeNode's operator new and delete. OctoMap allocates every node
/// on its own with new; through malloc a 24-byte node costs a 32-byte chunk and, when a map is
/// read, malloc's bookkeeping costs more than parsing the file. Here a node costs its 24 bytes,
/// and allocating or freeing one is a pop or a push on the calling thread's free list.
///
/// Blocks come from chunks of kChunkBytes that are never given back to the system: freed blocks
/// are reused by later nodes, of any tree, in any thread (a thread that ends hands its free
/// blocks to the others). Thread-safe.
class NodePool {
 public:
  static constexpr std::size_t kBlockBytes = 24;
  /// 2 MiB, a transparent huge page: each chunk is aligned to it and asks the kernel for one.
  static constexpr std::size_t kChunkBytes = std::size_t{1} << 21;

  /// A block of kBlockBytes, aligned for any node; throws std::bad_alloc when out of memory.
  static void* allocate();
  /// Gives back a block from allocate() (nullptr is ignored).
  static void release(void* block) noexcept;
  /// Bytes of chunks taken from the system so far (the pool's whole footprint).
  static std::size_t reservedBytes();
};

}  // namespace octotrav
