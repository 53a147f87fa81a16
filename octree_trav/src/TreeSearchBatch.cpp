#include "octree_trav/TreeSearchBatch.h"

#include <algorithm>

namespace octotrav {

void searchTreeBatch(const TravOcTree& tree, const octomap::OcTreeKey* keys, std::size_t n,
                     TravOcTreeNode** out) {
  TravOcTreeNode* root = tree.getRoot();
  for (std::size_t i = 0; i < n; ++i) out[i] = root;
  if (!root) return;
  // out[i] walks down key i's path; `open` holds the keys whose walk goes on.
  constexpr std::size_t kLanes = 64;
  std::size_t open[kLanes];
  const unsigned depth_max = tree.getTreeDepth();
  for (std::size_t base = 0; base < n; base += kLanes) {
    const std::size_t m = std::min(kLanes, n - base);
    std::size_t n_open = 0;
    for (std::size_t j = 0; j < m; ++j) open[n_open++] = base + j;
    for (unsigned d = 0; d < depth_max && n_open > 0; ++d) {
      // Every open path's node, then its children array: fetched for all before any is read.
      for (std::size_t j = 0; j < n_open; ++j) __builtin_prefetch(out[open[j]]);
      for (std::size_t j = 0; j < n_open; ++j) {
        if (const void* c = out[open[j]]->childrenArray()) __builtin_prefetch(c);
      }
      std::size_t kept = 0;
      for (std::size_t j = 0; j < n_open; ++j) {
        const std::size_t i = open[j];
        if (!tree.nodeHasChildren(out[i])) continue;  // a leaf, or pruned: it stands for the key
        const unsigned pos = octomap::computeChildIdx(keys[i], static_cast<int>(depth_max - 1 - d));
        out[i] = tree.nodeChildExists(out[i], pos) ? tree.getNodeChild(out[i], pos) : nullptr;
        if (out[i]) open[kept++] = i;
      }
      n_open = kept;
    }
    // The nodes found, read next by the caller.
    for (std::size_t j = 0; j < m; ++j) {
      if (out[base + j]) __builtin_prefetch(out[base + j]);
    }
  }
}

}  // namespace octotrav
