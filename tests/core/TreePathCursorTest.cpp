#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "octree_trav/MortonKey.h"
#include "octree_trav/TravOcTree.h"
#include "octree_trav/TreePathCursor.h"
#include "octree_trav/TreeSearchBatch.h"

namespace octotrav {
namespace {

// A tree with dense blocks (pruned where all eight children agree), scattered voxels and free
// space around them, so that keys end at full depth, at pruned nodes and where a path stops.
std::unique_ptr<TravOcTree> mixedTree() {
  auto tree = std::make_unique<TravOcTree>(0.1);
  for (int x = 0; x < 8; ++x)
    for (int y = 0; y < 8; ++y)
      for (int z = 0; z < 8; ++z)
        tree->updateNode(octomap::point3d(x * 0.1f, y * 0.1f, z * 0.1f), true);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-3.f, 3.f);
  for (int i = 0; i < 3000; ++i) {
    tree->updateNode(octomap::point3d(u(rng), u(rng), 0.5f * u(rng)), i % 3 != 0);
  }
  tree->prune();
  return tree;
}

void expectSameAsSearch(const TravOcTree& tree, const std::vector<octomap::OcTreeKey>& keys,
                        bool both = true) {
  TreePathCursor cursor(tree);
  std::size_t found = 0, missing = 0;
  for (const auto& k : keys) {
    TravOcTreeNode* expected = tree.search(k);
    ASSERT_EQ(cursor.search(k), expected) << k[0] << " " << k[1] << " " << k[2];
    (expected ? found : missing) += 1;
  }
  if (!both) return;
  EXPECT_GT(found, 0u);
  EXPECT_GT(missing, 0u);
}

TEST(TreePathCursor, FindsWhatSearchFindsInAnyOrder) {
  const auto tree = mixedTree();
  const octomap::OcTreeKey c = tree->coordToKey(octomap::point3d(0.f, 0.f, 0.f));
  std::vector<octomap::OcTreeKey> keys;
  for (int dx = -40; dx <= 40; ++dx)
    for (int dy = -40; dy <= 40; dy += 3)
      for (int dz = -6; dz <= 12; dz += 2)
        keys.emplace_back(static_cast<uint16_t>(c[0] + dx), static_cast<uint16_t>(c[1] + dy),
                          static_cast<uint16_t>(c[2] + dz));
  expectSameAsSearch(*tree, keys);  // row by row
  std::sort(keys.begin(), keys.end(),
            [](const auto& a, const auto& b) { return mortonOf(a) < mortonOf(b); });
  expectSameAsSearch(*tree, keys);  // in Morton order, as a scan's keys come
  std::shuffle(keys.begin(), keys.end(), std::mt19937(3));
  expectSameAsSearch(*tree, keys);  // no order at all
  // The same key twice in a row, and keys far apart (different children of the root).
  std::vector<octomap::OcTreeKey> odd = {keys[0],
                                         keys[0],
                                         keys[1],
                                         keys[1],
                                         octomap::OcTreeKey(0, 0, 0),
                                         keys[2],
                                         octomap::OcTreeKey(65535, 65535, 65535),
                                         keys[2]};
  expectSameAsSearch(*tree, odd, false);
}

TEST(TreePathCursor, AnEmptyTreeFindsNothing) {
  TravOcTree tree(0.1);
  TreePathCursor cursor(tree);
  EXPECT_EQ(cursor.search(octomap::OcTreeKey(32768, 32768, 32768)), nullptr);
  EXPECT_EQ(cursor.search(octomap::OcTreeKey(32768, 32768, 32768)), nullptr);
}

// searchTreeBatch finds what search() finds, for batches of any size (more than one window of
// paths, and a part window), keys that end at leaves, at pruned nodes and where a path stops.
TEST(SearchTreeBatch, FindsWhatSearchFinds) {
  const auto tree = mixedTree();
  const octomap::OcTreeKey c = tree->coordToKey(octomap::point3d(0.f, 0.f, 0.f));
  std::vector<octomap::OcTreeKey> keys;
  for (int dx = -40; dx <= 40; dx += 2)
    for (int dy = -40; dy <= 40; dy += 3)
      for (int dz = -6; dz <= 12; dz += 3)
        keys.emplace_back(static_cast<uint16_t>(c[0] + dx), static_cast<uint16_t>(c[1] + dy),
                          static_cast<uint16_t>(c[2] + dz));
  keys.emplace_back(0, 0, 0);
  keys.emplace_back(65535, 65535, 65535);
  std::shuffle(keys.begin(), keys.end(), std::mt19937(5));
  for (const std::size_t n :
       {keys.size(), std::size_t{1}, std::size_t{64}, std::size_t{65}, std::size_t{200}}) {
    std::vector<TravOcTreeNode*> found(n, reinterpret_cast<TravOcTreeNode*>(1));
    searchTreeBatch(*tree, keys.data(), n, found.data());
    std::size_t hits = 0, misses = 0, pruned = 0;
    for (std::size_t i = 0; i < n; ++i) {
      TravOcTreeNode* expected = tree->search(keys[i]);
      ASSERT_EQ(found[i], expected) << "batch of " << n << ", key " << i;
      (expected ? hits : misses) += 1;
      pruned += expected && expected == tree->search(keys[i], tree->getTreeDepth() - 1);
    }
    if (n == keys.size()) {
      EXPECT_GT(hits, 0u);
      EXPECT_GT(misses, 0u);
      EXPECT_GT(pruned, 0u);  // the dense block's pruned nodes answer for their leaves
    }
  }
  searchTreeBatch(*tree, keys.data(), 0, nullptr);  // nothing to find
}

TEST(SearchTreeBatch, AnEmptyTreeFindsNothing) {
  TravOcTree tree(0.1);
  const octomap::OcTreeKey keys[2] = {octomap::OcTreeKey(32768, 32768, 32768),
                                      octomap::OcTreeKey(1, 2, 3)};
  TravOcTreeNode* found[2] = {reinterpret_cast<TravOcTreeNode*>(1),
                              reinterpret_cast<TravOcTreeNode*>(1)};
  searchTreeBatch(tree, keys, 2, found);
  EXPECT_EQ(found[0], nullptr);
  EXPECT_EQ(found[1], nullptr);
}

}  // namespace
}  // namespace octotrav
