#pragma once

#include <cstddef>

#include "octree_trav/TravOcTree.h"

namespace octotrav {

/// Finds the nodes of several keys at once, all paths a level at a time: each level's nodes
/// are fetched for every key before any is read, so their cache misses overlap (a search alone
/// waits for each node of its path in turn; the last levels of a large tree are mostly misses).
/// out[i] is what TravOcTree::search(keys[i]) returns: the leaf, the pruned node that stands for
/// it, or nullptr where the path ends. Reads the tree only.
void searchTreeBatch(const TravOcTree& tree, const octomap::OcTreeKey* keys, std::size_t n,
                     TravOcTreeNode** out);

}  // namespace octotrav
