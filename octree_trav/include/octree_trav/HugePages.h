#pragma once

#include <cstddef>

namespace octotrav {

/// Asks the kernel to back the 2 MB-aligned part of [p, p + bytes) with transparent huge pages
/// (where it allows them for memory that asks: Debian's "madvise" mode): one page fault for 2 MB
/// instead of 512, and far fewer TLB misses in a large tree or table. Advice only: ignored where
/// unsupported, and the memory behaves the same either way.
void adviseHugePages(void* p, std::size_t bytes);

}  // namespace octotrav
