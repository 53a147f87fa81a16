#include <algorithm>
#include <atomic>
#include <limits>

#include "octree_trav/MortonKey.h"
#include "octree_trav/TravOcTree.h"
#include "octree_trav/WorkerPool.h"

namespace octotrav {

struct TravOcTree::BatchContext {
  const std::vector<float>& heights;
  std::vector<octomap::OcTreeKey>& changed;
  std::vector<TravOcTreeNode>* leaves;  // null: not asked for
  float hit_log, miss_log, clamp_min, clamp_max;
  unsigned threads;  // 2: may split a subtree between two threads; 1: inside such a split
};

namespace {
// Fewer updates than this under a node are not worth a thread.
constexpr std::ptrdiff_t kMinUpdatesPerThread = 2048;
}  // namespace

void TravOcTree::applyKeyUpdates(const std::vector<KeyUpdate>& updates,
                                 const std::vector<float>& heights,
                                 std::vector<octomap::OcTreeKey>& changed, unsigned threads,
                                 std::vector<TravOcTreeNode>* changed_leaves) {
  if (updates.empty()) return;
  BatchContext ctx{heights,
                   changed,
                   changed_leaves,
                   prob_hit_log,
                   prob_miss_log,
                   clamping_thres_min,
                   clamping_thres_max,
                   std::min(threads, 2u)};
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
  const auto updateLeaf = [&](TravOcTreeNode* leaf, bool created, const KeyUpdate& u) {
    const bool was_occupied = !created && isNodeOccupied(leaf);
    if (u.hit) {
      updateNodeLogOdds(leaf, ctx.hit_log);
      for (uint32_t i = 0; i < u.sample_count; ++i) {
        leaf->addHeightSample(ctx.heights[u.sample_begin + i]);
      }
      ctx.changed.push_back(u.key);
      if (ctx.leaves) ctx.leaves->push_back(*leaf);
    } else {
      updateNodeLogOdds(leaf, ctx.miss_log);
      if (was_occupied && !isNodeOccupied(leaf)) {
        ctx.changed.push_back(u.key);
        if (ctx.leaves) ctx.leaves->push_back(*leaf);
      }
    }
  };
  // After the children: prune, or take the children's maximum (OctoMap's
  // updateOccupancyChildren), both from one pass over the children; pruneNode is asked only
  // when all eight exist with one value, which its collapsing rule requires.
  const auto finish = [&] {
    float max_log_odds = -std::numeric_limits<float>::max();
    bool maybe_collapsible = true;
    const TravOcTreeNode* first = nodeChildExists(node, 0) ? getNodeChild(node, 0) : nullptr;
    for (unsigned i = 0; i < 8; ++i) {
      if (!nodeChildExists(node, i)) {
        maybe_collapsible = false;
        continue;
      }
      const TravOcTreeNode* c = getNodeChild(node, i);
      const float l = c->getLogOdds();
      if (l > max_log_odds) max_log_odds = l;
      if (first == nullptr || c->getValue() != first->getValue()) maybe_collapsible = false;
    }
    if (maybe_collapsible && pruneNode(node)) return;
    node->setLogOdds(max_log_odds);
  };
  if (depth == tree_depth) {
    // One key per leaf: the batch holds each key once.
    updateLeaf(node, just_created, *begin);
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
  if (depth + 1 == tree_depth) {
    // The leaves' parent: each update is a child of its own, in child order (no runs to find,
    // no thread split at this size, no call per leaf).
    // The leaves first asked for together: each is a cache miss of its own, and the updates
    // below would otherwise wait for them one after the other.
    if (nodeHasChildren(node)) {
      for (const KeyUpdate* u = begin; u != end; ++u) {
        const unsigned ci = static_cast<unsigned>(u->morton & 7u);
        if (nodeChildExists(node, ci)) __builtin_prefetch(getNodeChild(node, ci));
      }
    }
    for (const KeyUpdate* u = begin; u != end; ++u) {
      const unsigned ci = static_cast<unsigned>(u->morton & 7u);
      const bool created = !nodeChildExists(node, ci);
      if (created) createNodeChild(node, ci);
      updateLeaf(getNodeChild(node, ci), created, *u);
    }
    finish();
    return;
  }
  // The updates of one child share the code's bits above this depth's: a sorted run, found by
  // a binary search (most nodes near the root have one child in the batch: one comparison).
  const unsigned shift = 3 * (tree_depth - 1 - depth);
  struct Run {
    unsigned child;
    const KeyUpdate *begin, *end;
  };
  Run runs[8];
  unsigned n_runs = 0;
  for (const KeyUpdate* run = begin; run != end;) {
    const uint64_t prefix = run->morton >> shift;
    const KeyUpdate* run_end = ((end - 1)->morton >> shift) == prefix
                                   ? end
                                   : std::partition_point(run + 1, end, [&](const KeyUpdate& u) {
                                       return (u.morton >> shift) == prefix;
                                     });
    runs[n_runs++] = Run{mortonChildAt(run->morton, depth, tree_depth), run, run_end};
    run = run_end;
  }
  // The existing children, asked for together before the descent reaches each.
  if (nodeHasChildren(node)) {
    for (unsigned i = 0; i < n_runs; ++i) {
      if (nodeChildExists(node, runs[i].child))
        __builtin_prefetch(getNodeChild(node, runs[i].child));
    }
  }
  const auto child = [&](const Run& r, bool& created) {
    created = !nodeChildExists(node, r.child);
    if (created) createNodeChild(node, r.child);
    return getNodeChild(node, r.child);
  };
  // Two threads at the first node whose runs split into two shares of a similar size (a run
  // holding most of the updates is descended into instead).
  std::size_t split = n_runs;
  const std::ptrdiff_t total = end - begin;
  if (ctx.threads > 1 && n_runs > 1 && total >= 2 * kMinUpdatesPerThread) {
    std::ptrdiff_t largest = 0;
    for (unsigned i = 0; i < n_runs; ++i) largest = std::max(largest, runs[i].end - runs[i].begin);
    if (largest * 10 <= total * 7) {
      for (split = 1; split + 1 < n_runs && (runs[split].end - begin) * 2 <= total; ++split) {
      }
    }
  }
  if (split == n_runs) {
    for (unsigned i = 0; i < n_runs; ++i) {
      bool created = false;
      TravOcTreeNode* c = child(runs[i], created);
      applyKeyUpdatesRecurs(c, created, depth + 1, runs[i].begin, runs[i].end, ctx);
    }
  } else {
    // The runs from `split` on go to a second thread. The children are made here first (the
    // node's child array is shared), and the second thread's node counts go to a tree of its
    // own, added to this one's afterwards: nothing is written by both threads.
    TravOcTreeNode* children[8];
    bool created[8];
    for (unsigned i = 0; i < n_runs; ++i) children[i] = child(runs[i], created[i]);
    TravOcTree counter(resolution);
    counter.setClampingThresMin(getClampingThresMin());
    counter.setClampingThresMax(getClampingThresMax());
    counter.setOccupancyThres(getOccupancyThres());
    std::vector<octomap::OcTreeKey> changed_second;
    std::vector<TravOcTreeNode> leaves_second;
    BatchContext first = ctx;
    BatchContext second{ctx.heights,
                        changed_second,
                        ctx.leaves ? &leaves_second : nullptr,
                        ctx.hit_log,
                        ctx.miss_log,
                        ctx.clamp_min,
                        ctx.clamp_max,
                        1u};
    first.threads = 1;
    // The two halves go to whichever thread takes them (both to this one if no helper is free).
    std::atomic<int> next_half{0};
    WorkerPool::shared().run(1, [&] {
      for (int half; (half = next_half.fetch_add(1, std::memory_order_relaxed)) < 2;) {
        if (half == 0) {
          for (std::size_t i = 0; i < split; ++i) {
            applyKeyUpdatesRecurs(children[i], created[i], depth + 1, runs[i].begin, runs[i].end,
                                  first);
          }
        } else {
          for (std::size_t i = split; i < n_runs; ++i) {
            counter.applyKeyUpdatesRecurs(children[i], created[i], depth + 1, runs[i].begin,
                                          runs[i].end, second);
          }
        }
      }
    });
    tree_size += counter.tree_size;  // modulo 2^64: a net loss of nodes adds up right
    counter.tree_size = 0;
    if (counter.size_changed) size_changed = true;
    ctx.changed.insert(ctx.changed.end(), changed_second.begin(), changed_second.end());
    if (ctx.leaves)
      ctx.leaves->insert(ctx.leaves->end(), leaves_second.begin(), leaves_second.end());
  }
  finish();
}

}  // namespace octotrav
