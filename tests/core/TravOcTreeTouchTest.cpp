// The last touch time lives in TravOcTree's side table, not in the node: it must follow the
// node through files, be counted in memoryUsage(), and never leak from a deleted node.
#include <gtest/gtest.h>

#include <sstream>

#include "octree_trav/TravOcTree.h"

namespace octotrav {
namespace {

std::unique_ptr<TravOcTree> readBack(const TravOcTree& t) {
  std::istringstream s(t.serialize());
  auto r = TravOcTree::readStream(s, "memory");
  EXPECT_TRUE(r.isOk()) << r.status().message();
  return r.isOk() ? std::move(r.value()) : nullptr;
}

TEST(TravOcTreeTouch, KeepsTheLatestTouchPerNode) {
  TravOcTree tree(0.05);
  const octomap::OcTreeKey k = tree.coordToKey(octomap::point3d(0.3f, -0.2f, 0.1f));
  EXPECT_EQ(tree.touch(k, 10.0), nullptr);  // no node: nothing to touch
  tree.updateNode(k, true);
  ASSERT_NE(tree.touch(k, 1700000000.7), nullptr);
  tree.touch(k, 1600000000.0);  // an older contact does not move it back
  EXPECT_EQ(tree.lastTouchSeconds(k), 1700000000u);
  EXPECT_EQ(tree.search(k)->touchCount(), 2);
  EXPECT_TRUE(tree.search(k)->isTouched());
  const octomap::OcTreeKey other = tree.coordToKey(octomap::point3d(1.f, 1.f, 0.f));
  EXPECT_EQ(tree.lastTouchSeconds(other), 0u);
}

TEST(TravOcTreeTouch, SurvivesTheFileOnLeavesAndOnPrunedNodes) {
  TravOcTree tree(0.1);
  // Eight occupied siblings prune into one node at depth 15; touching a key under it touches
  // that node.
  const octomap::OcTreeKey base = tree.coordToKey(octomap::point3d(0.05f, 0.05f, 0.05f));
  octomap::OcTreeKey corner = base;
  for (unsigned i = 0; i < 3; ++i) corner[i] = static_cast<uint16_t>(base[i] & ~1u);
  for (unsigned c = 0; c < 8; ++c) {
    octomap::OcTreeKey k(static_cast<uint16_t>(corner[0] + (c & 1)),
                         static_cast<uint16_t>(corner[1] + ((c >> 1) & 1)),
                         static_cast<uint16_t>(corner[2] + ((c >> 2) & 1)));
    tree.updateNode(k, true);
  }
  ASSERT_EQ(tree.search(corner), tree.search(corner, 15));  // pruned
  tree.touch(corner, 4242.0);
  const octomap::OcTreeKey leaf = tree.coordToKey(octomap::point3d(2.05f, 1.05f, 0.05f));
  tree.updateNode(leaf, true);
  tree.touch(leaf, 77.0);
  auto back = readBack(tree);
  ASSERT_NE(back, nullptr);
  EXPECT_EQ(back->lastTouchSeconds(corner), 4242u);
  EXPECT_EQ(back->lastTouchSeconds(leaf), 77u);
  EXPECT_EQ(back->search(leaf)->touchCount(), 1);
  // And once more: the bytes are stable.
  EXPECT_EQ(readBack(*back)->serialize(), back->serialize());
}

TEST(TravOcTreeTouch, AClearedTreeLeavesNoTouchBehind) {
  TravOcTree tree(0.05);
  const octomap::OcTreeKey k = tree.coordToKey(octomap::point3d(0.f, 0.f, 0.f));
  tree.updateNode(k, true);
  tree.touch(k, 500.0);
  tree.clear();
  tree.updateNode(k, true);
  EXPECT_EQ(tree.lastTouchSeconds(k), 0u);
  tree.touch(k, 20.0);
  EXPECT_EQ(tree.lastTouchSeconds(k), 20u);
}

TEST(TravOcTreeTouch, ANodeNeverTouchedIgnoresAStaleEntry) {
  // Deleting nodes through OctoMap's base class leaves their entries: a node never touched
  // reads 0 and its first touch starts afresh.
  TravOcTree tree(0.05);
  const octomap::OcTreeKey k = tree.coordToKey(octomap::point3d(0.f, 0.f, 0.f));
  tree.updateNode(k, true);
  tree.touch(k, 500.0);
  tree.octomap::OccupancyOcTreeBase<TravOcTreeNode>::clear();
  tree.updateNode(k, true);
  EXPECT_EQ(tree.lastTouchSeconds(k), 0u);
  tree.touch(k, 20.0);
  EXPECT_EQ(tree.lastTouchSeconds(k), 20u);
}

TEST(TravOcTreeTouch, MemoryUsageCountsTheSideTable) {
  TravOcTree tree(0.05);
  for (int i = 0; i < 100; ++i) tree.updateNode(octomap::point3d(0.05f * i, 0.f, 0.f), true);
  const std::size_t nodes = tree.octomap::OccupancyOcTreeBase<TravOcTreeNode>::memoryUsage();
  EXPECT_EQ(tree.memoryUsage(), nodes + tree.sideTableMemoryUsage());
  for (int i = 0; i < 100; ++i) tree.touch(tree.coordToKey(0.05 * i, 0.0, 0.0), 1.0 + i);
  EXPECT_GE(tree.sideTableMemoryUsage(), 100 * (sizeof(uint64_t) + sizeof(uint32_t)));
  EXPECT_EQ(tree.memoryUsage(), nodes + tree.sideTableMemoryUsage());
  EXPECT_EQ(tree.memoryUsageNode(), 24u);
}

}  // namespace
}  // namespace octotrav
