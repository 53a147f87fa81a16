#include <algorithm>

#include "octree_trav/MortonKey.h"
#include "octree_trav/TravOcTree.h"

namespace octotrav {

struct TravOcTree::BatchContext {
  const std::vector<float>& heights;
  std::vector<octomap::OcTreeKey>& changed;
  float hit_log, miss_log, clamp_min, clamp_max;
};

void TravOcTree::applyKeyUpdates(const std::vector<KeyUpdate>& updates,
                                 const std::vector<float>& heights,
                                 std::vector<octomap::OcTreeKey>& changed) {
  if (updates.empty()) return;
  BatchContext ctx{heights,           changed, prob_hit_log, prob_miss_log, clamping_thres_min,
                   clamping_thres_max};
  bool created_root = false;
  if (root == nullptr) {
    root = new TravOcTreeNode();
    ++tree_size;
    created_root = true;
  }
  applyKeyUpdatesRecurs(root, created_root, 0, updates.data(), updates.data() + updates.size(),
                        ctx);
}

void TravOcTree::applyKeyUpdatesRecurs(TravOcTreeNode* node, bool just_created, unsigned depth,
                                       const KeyUpdate* begin, const KeyUpdate* end,
                                       BatchContext& ctx) {
  if (depth == tree_depth) {
    // One key per leaf: the batch holds each key once.
    const KeyUpdate& u = *begin;
    const bool was_occupied = !just_created && isNodeOccupied(node);
    if (u.hit) {
      updateNodeLogOdds(node, ctx.hit_log);
      for (uint32_t i = 0; i < u.sample_count; ++i) {
        node->addHeightSample(ctx.heights[u.sample_begin + i]);
      }
      ctx.changed.push_back(u.key);
    } else {
      updateNodeLogOdds(node, ctx.miss_log);
      if (was_occupied && !isNodeOccupied(node)) ctx.changed.push_back(u.key);
    }
    return;
  }
  if (!just_created && !nodeHasChildren(node)) {
    // A pruned leaf. Misses into space already clamped free change nothing (OctoMap's early
    // abort); anything else needs its children.
    bool all_noop_misses = node->getLogOdds() <= ctx.clamp_min;
    for (const KeyUpdate* u = begin; all_noop_misses && u != end; ++u) {
      if (u->hit) all_noop_misses = false;
    }
    if (all_noop_misses) return;
    expandNode(node);
  }
  // The updates of one child share the code's bits above this depth's: a sorted run, found by
  // a binary search (most nodes near the root have one child in the batch: one comparison).
  const unsigned shift = 3 * (tree_depth - 1 - depth);
  const KeyUpdate* run = begin;
  while (run != end) {
    const unsigned child = mortonChildAt(run->morton, depth, tree_depth);
    const uint64_t prefix = run->morton >> shift;
    const KeyUpdate* run_end = ((end - 1)->morton >> shift) == prefix
                                   ? end
                                   : std::partition_point(run + 1, end, [&](const KeyUpdate& u) {
                                       return (u.morton >> shift) == prefix;
                                     });
    bool created = false;
    if (!nodeChildExists(node, child)) {
      createNodeChild(node, child);
      created = true;
    }
    applyKeyUpdatesRecurs(getNodeChild(node, child), created, depth + 1, run, run_end, ctx);
    run = run_end;
  }
  if (!pruneNode(node)) node->updateOccupancyChildren();
}

}  // namespace octotrav
