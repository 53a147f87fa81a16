#pragma once

#include <array>
#include <cstdint>

#include "octree_trav/TravOcTree.h"

namespace octotrav {

/// OcTree::search(key) for keys that come near each other (a cell's voxels, a scan's keys in
/// Morton order): it keeps the path of the last search and starts the next one from the
/// deepest node the two keys share, instead of from the root (a chain of 16 cache misses).
/// The same result as search(key). Valid while the tree's structure stays as it is: node
/// payloads may change, no node may be created, pruned or deleted. One per thread.
class TreePathCursor {
 public:
  explicit TreePathCursor(const TravOcTree& tree) : tree_(tree) {}

  TravOcTreeNode* search(const octomap::OcTreeKey& key) {
    const unsigned depth_max = tree_.getTreeDepth();
    unsigned d = 0;  // the depth of the shared node to start from
    if (valid_) {
      const unsigned diff =
          static_cast<unsigned>((key[0] ^ last_[0]) | (key[1] ^ last_[1]) | (key[2] ^ last_[2]));
      // The child taken at depth d follows key bit depth_max - 1 - d: the paths part at the
      // depth of the highest bit that differs.
      const unsigned shared = diff == 0 ? depth_max : depth_max - 1 - (31 - __builtin_clz(diff));
      d = shared < reached_ ? shared : reached_;
    } else {
      path_[0] = tree_.getRoot();
      if (!path_[0]) return nullptr;
    }
    TravOcTreeNode* node = path_[d];
    while (d < depth_max && tree_.nodeHasChildren(node)) {
      const unsigned pos = octomap::computeChildIdx(key, static_cast<int>(depth_max - 1 - d));
      if (!tree_.nodeChildExists(node, pos)) {
        // The path ends above the key's leaf: only the nodes down to here are shared.
        remember(key, d);
        return nullptr;
      }
      node = tree_.getNodeChild(node, pos);
      path_[++d] = node;
    }
    remember(key, d);
    return node;
  }

 private:
  void remember(const octomap::OcTreeKey& key, unsigned depth) {
    last_ = key;
    reached_ = depth;
    valid_ = true;
  }

  const TravOcTree& tree_;
  std::array<TravOcTreeNode*, 17> path_{};  // path_[d]: the node at depth d on last_'s path
  octomap::OcTreeKey last_;
  unsigned reached_ = 0;  // the depth of the deepest node path_ holds for last_
  bool valid_ = false;
};

}  // namespace octotrav
