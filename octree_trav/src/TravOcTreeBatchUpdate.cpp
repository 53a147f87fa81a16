#include <algorithm>
#include <atomic>
#include <limits>
#include <memory>

#include "octree_trav/MortonKey.h"
#include "octree_trav/TravOcTree.h"
#include "octree_trav/WorkerPool.h"

namespace octotrav {

struct TravOcTree::BatchContext {
  const std::vector<float>& heights;
  float sensor_z;  // a height sample above it was seen from below
  std::vector<octomap::OcTreeKey>& changed;
  std::vector<TravOcTreeNode>* leaves;  // null: not asked for
  std::vector<uint64_t>* clamped;       // null: not asked for
  std::vector<uint64_t>* created_free;  // null: not asked for
  float hit_log, miss_log, clamp_min, clamp_max;
};

struct TravOcTree::BatchPlan {
  struct Task {
    TravOcTreeNode* node;
    bool created;
    unsigned depth;
    const KeyUpdate *begin, *end;
  };
  std::vector<Task> tasks;             // in batch order
  std::vector<TravOcTreeNode*> above;  // the nodes above the tasks, each after its children
};

namespace {
// Fewer updates than this are not worth a second thread.
constexpr std::ptrdiff_t kMinUpdatesPerThread = 2048;
// Tasks per thread: enough that the threads end together whatever the subtrees cost (with two
// fixed halves one thread waited for the other), few enough that each stays a long run of
// neighbouring keys.
constexpr std::ptrdiff_t kTasksPerThread = 8;

struct Run {
  unsigned child;
  const KeyUpdate *begin, *end;
};

// The updates of each child of a node at `depth`: sorted runs sharing the code's bits above
// it, found by a binary search (most nodes near the root have one child in the batch).
unsigned runsOf(const KeyUpdate* begin, const KeyUpdate* end, unsigned depth, unsigned tree_depth,
                Run (&runs)[8]) {
  const unsigned shift = 3 * (tree_depth - 1 - depth);
  unsigned n = 0;
  for (const KeyUpdate* run = begin; run != end;) {
    const uint64_t prefix = run->morton >> shift;
    const KeyUpdate* run_end = ((end - 1)->morton >> shift) == prefix
                                   ? end
                                   : std::partition_point(run + 1, end, [&](const KeyUpdate& u) {
                                       return (u.morton >> shift) == prefix;
                                     });
    runs[n++] = Run{mortonChildAt(run->morton, depth, tree_depth), run, run_end};
    run = run_end;
  }
  return n;
}
}  // namespace

void TravOcTree::applyKeyUpdates(const std::vector<KeyUpdate>& updates,
                                 const std::vector<float>& heights, float sensor_z,
                                 std::vector<octomap::OcTreeKey>& changed, unsigned threads,
                                 std::vector<TravOcTreeNode>* changed_leaves,
                                 std::vector<uint64_t>* clamped_misses,
                                 std::vector<uint64_t>* created_free) {
  applyKeyUpdates(updates.data(), updates.data() + updates.size(), heights, sensor_z, changed,
                  threads, changed_leaves, clamped_misses, created_free);
}

void TravOcTree::applyKeyUpdates(const KeyUpdate* first, const KeyUpdate* last,
                                 const std::vector<float>& heights, float sensor_z,
                                 std::vector<octomap::OcTreeKey>& changed, unsigned threads,
                                 std::vector<TravOcTreeNode>* changed_leaves,
                                 std::vector<uint64_t>* clamped_misses,
                                 std::vector<uint64_t>* created_free) {
  if (first == last) return;
  const auto context = [&](std::vector<octomap::OcTreeKey>& c, std::vector<TravOcTreeNode>* l,
                           std::vector<uint64_t>* m, std::vector<uint64_t>* f) {
    return BatchContext{
        heights,           sensor_z, c, l, m, f, prob_hit_log, prob_miss_log, clamping_thres_min,
        clamping_thres_max};
  };
  bool created_root = false;
  if (root == nullptr) {
    root = new TravOcTreeNode();
    ++tree_size;
    created_root = true;
  }
  const std::ptrdiff_t total = last - first;
  threads = std::max(
      1u, std::min<unsigned>(threads, static_cast<unsigned>(total / kMinUpdatesPerThread)));
  if (threads == 1) {
    BatchContext ctx = context(changed, changed_leaves, clamped_misses, created_free);
    applyKeyUpdatesRecurs(root, created_root, 0, first, last, ctx);
    return;
  }

  // The batch as subtrees taken by whichever thread is free. Each task writes its changes to a
  // list of its own, joined in task order after (the batch order), and each thread counts the
  // nodes it makes and frees in a tree of its own: nothing is written by two threads.
  BatchPlan plan;
  const std::ptrdiff_t grain =
      std::max<std::ptrdiff_t>(kMinUpdatesPerThread / 4, total / (kTasksPerThread * threads));
  planKeyUpdates(root, created_root, 0, first, last, grain, clamping_thres_min, plan);
  const std::size_t n_tasks = plan.tasks.size();
  std::vector<std::vector<octomap::OcTreeKey>> changed_of(n_tasks);
  std::vector<std::vector<TravOcTreeNode>> leaves_of(changed_leaves ? n_tasks : 0);
  std::vector<std::vector<uint64_t>> clamped_of(clamped_misses ? n_tasks : 0);
  std::vector<std::vector<uint64_t>> created_of(created_free ? n_tasks : 0);
  std::vector<std::unique_ptr<TravOcTree>> counters(threads);
  for (auto& c : counters) {
    c = std::make_unique<TravOcTree>(resolution);
    c->setClampingThresMin(getClampingThresMin());
    c->setClampingThresMax(getClampingThresMax());
    c->setOccupancyThres(getOccupancyThres());
  }
  std::atomic<unsigned> next_slot{0};
  std::atomic<std::size_t> next_task{0};
  WorkerPool::shared().run(threads - 1, [&] {
    TravOcTree& counter = *counters[next_slot.fetch_add(1, std::memory_order_relaxed)];
    for (std::size_t i; (i = next_task.fetch_add(1, std::memory_order_relaxed)) < n_tasks;) {
      const BatchPlan::Task& t = plan.tasks[i];
      BatchContext ctx = context(changed_of[i], changed_leaves ? &leaves_of[i] : nullptr,
                                 clamped_misses ? &clamped_of[i] : nullptr,
                                 created_free ? &created_of[i] : nullptr);
      counter.applyKeyUpdatesRecurs(t.node, t.created, t.depth, t.begin, t.end, ctx);
    }
  });
  for (auto& c : counters) {
    tree_size += c->tree_size;  // modulo 2^64: a net loss of nodes adds up right
    c->tree_size = 0;
    if (c->size_changed) size_changed = true;
  }
  for (TravOcTreeNode* node : plan.above) finishKeyUpdates(node);
  for (std::size_t i = 0; i < n_tasks; ++i) {
    changed.insert(changed.end(), changed_of[i].begin(), changed_of[i].end());
    if (changed_leaves) {
      changed_leaves->insert(changed_leaves->end(), leaves_of[i].begin(), leaves_of[i].end());
    }
    if (clamped_misses) {
      clamped_misses->insert(clamped_misses->end(), clamped_of[i].begin(), clamped_of[i].end());
    }
    if (created_free) {
      created_free->insert(created_free->end(), created_of[i].begin(), created_of[i].end());
    }
  }
}

bool TravOcTree::onlyNoopMisses(const TravOcTreeNode* node, const KeyUpdate* begin,
                                const KeyUpdate* end, float clamp_min) {
  if (node->getLogOdds() > clamp_min) return false;
  for (const KeyUpdate* u = begin; u != end; ++u) {
    if (u->hit) return false;
  }
  return true;
}

void TravOcTree::finishKeyUpdates(TravOcTreeNode* node) {
  // OctoMap's updateOccupancyChildren and pruning from one pass over the children; pruneNode is
  // asked only when all eight exist with one value, which its collapsing rule requires.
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
}

void TravOcTree::planKeyUpdates(TravOcTreeNode* node, bool just_created, unsigned depth,
                                const KeyUpdate* begin, const KeyUpdate* end, std::ptrdiff_t grain,
                                float clamp_min, BatchPlan& plan) {
  if (end - begin <= grain || depth + 1 >= tree_depth) {
    plan.tasks.push_back(BatchPlan::Task{node, just_created, depth, begin, end});
    return;
  }
  if (!just_created && !nodeHasChildren(node)) {
    if (onlyNoopMisses(node, begin, end, clamp_min)) return;
    expandNode(node);
  }
  Run runs[8];
  const unsigned n_runs = runsOf(begin, end, depth, tree_depth, runs);
  for (unsigned i = 0; i < n_runs; ++i) {
    const bool created = !nodeChildExists(node, runs[i].child);
    if (created) createNodeChild(node, runs[i].child);
    planKeyUpdates(getNodeChild(node, runs[i].child), created, depth + 1, runs[i].begin,
                   runs[i].end, grain, clamp_min, plan);
  }
  plan.above.push_back(node);
}

void TravOcTree::applyKeyUpdatesRecurs(TravOcTreeNode* node, bool just_created, unsigned depth,
                                       const KeyUpdate* begin, const KeyUpdate* end,
                                       BatchContext& ctx) {
  // OctoMap's updateNodeLogOdds, the same float operations inlined: it is virtual, and the
  // addition it calls is compiled into liboctomap, two calls per update.
  const auto addLogOdds = [&](TravOcTreeNode* leaf, float delta) {
    float l = leaf->getLogOdds() + delta;
    if (l < ctx.clamp_min) {
      l = ctx.clamp_min;
    } else if (l > ctx.clamp_max) {
      l = ctx.clamp_max;
    }
    leaf->setLogOdds(l);
  };
  const auto updateLeaf = [&](TravOcTreeNode* leaf, bool created, const KeyUpdate& u) {
    const bool was_occupied = !created && isNodeOccupied(leaf);
    if (u.hit) {
      addLogOdds(leaf, ctx.hit_log);
      for (uint32_t i = 0; i < u.sample_count; ++i) {
        const float z = ctx.heights[u.sample_begin + i];
        leaf->addHeightSample(z, z > ctx.sensor_z);
      }
      ctx.changed.push_back(u.key);
      if (ctx.leaves) ctx.leaves->push_back(*leaf);
    } else {
      addLogOdds(leaf, ctx.miss_log);
      if (created && ctx.created_free) ctx.created_free->push_back(u.morton);
      if (was_occupied && !isNodeOccupied(leaf)) {
        ctx.changed.push_back(u.key);
        if (ctx.leaves) ctx.leaves->push_back(*leaf);
      } else if (ctx.clamped && leaf->getLogOdds() == ctx.clamp_min) {
        ctx.clamped->push_back(u.morton);
      }
    }
  };
  if (depth == tree_depth) {
    // One key per leaf: the batch holds each key once.
    updateLeaf(node, just_created, *begin);
    return;
  }
  if (!just_created && !nodeHasChildren(node)) {
    // A pruned leaf. Misses into space already clamped free change nothing (OctoMap's early
    // abort); anything else needs its children.
    if (onlyNoopMisses(node, begin, end, ctx.clamp_min)) return;
    expandNode(node);
  }
  if (depth + 1 == tree_depth) {
    // The leaves' parent: each update is a child of its own, in child order (no runs to find,
    // no call per leaf).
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
    finishKeyUpdates(node);
    return;
  }
  Run runs[8];
  const unsigned n_runs = runsOf(begin, end, depth, tree_depth, runs);
  // The existing children, asked for together before the descent reaches each.
  if (nodeHasChildren(node)) {
    for (unsigned i = 0; i < n_runs; ++i) {
      if (nodeChildExists(node, runs[i].child))
        __builtin_prefetch(getNodeChild(node, runs[i].child));
    }
  }
  for (unsigned i = 0; i < n_runs; ++i) {
    const bool created = !nodeChildExists(node, runs[i].child);
    if (created) createNodeChild(node, runs[i].child);
    applyKeyUpdatesRecurs(getNodeChild(node, runs[i].child), created, depth + 1, runs[i].begin,
                          runs[i].end, ctx);
  }
  finishKeyUpdates(node);
}

}  // namespace octotrav
