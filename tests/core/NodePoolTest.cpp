// NodePool hands out distinct aligned blocks, reuses freed ones, and lets blocks cross threads.
#include "octree_trav/NodePool.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <set>
#include <thread>
#include <vector>

#include "octree_trav/TravOcTree.h"

namespace octotrav {
namespace {

TEST(NodePool, BlocksAreDistinctAlignedAndReused) {
  std::vector<void*> blocks;
  std::set<std::uintptr_t> seen;
  // More than a chunk's worth, so that a second chunk is taken.
  const std::size_t n = NodePool::kChunkBytes / NodePool::kBlockBytes + 100;
  for (std::size_t i = 0; i < n; ++i) {
    void* b = NodePool::allocate();
    ASSERT_EQ(reinterpret_cast<std::uintptr_t>(b) % alignof(TravOcTreeNode), 0u);
    std::memset(b, static_cast<int>(i & 0xFF), NodePool::kBlockBytes);  // whole block usable
    ASSERT_TRUE(seen.insert(reinterpret_cast<std::uintptr_t>(b)).second) << "block handed twice";
    blocks.push_back(b);
  }
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(*static_cast<unsigned char*>(blocks[i]), i & 0xFF) << "blocks overlap";
  }
  const std::size_t reserved = NodePool::reservedBytes();
  for (void* b : blocks) NodePool::release(b);
  // Freed blocks serve the next ones: no new chunk.
  std::vector<void*> again;
  for (std::size_t i = 0; i < n; ++i) again.push_back(NodePool::allocate());
  EXPECT_EQ(NodePool::reservedBytes(), reserved);
  for (void* b : again) {
    EXPECT_TRUE(seen.count(reinterpret_cast<std::uintptr_t>(b))) << "a fresh block, not reuse";
  }
  for (void* b : again) NodePool::release(b);
  NodePool::release(nullptr);
}

TEST(NodePool, BlocksFreedByAThreadThatEndsServeOthers) {
  const std::size_t n = 2 * NodePool::kChunkBytes / NodePool::kBlockBytes;
  std::vector<void*> blocks(n);
  for (auto& b : blocks) b = NodePool::allocate();
  // Another thread frees them all and ends: its blocks go to the shared list.
  std::thread([&] {
    for (void* b : blocks) NodePool::release(b);
  }).join();
  const std::size_t reserved = NodePool::reservedBytes();
  // A third thread allocates as many: served from what the second one left.
  std::vector<void*> again(n);
  std::thread([&] {
    for (auto& b : again) b = NodePool::allocate();
  }).join();
  EXPECT_LE(NodePool::reservedBytes(), reserved + NodePool::kChunkBytes);
  for (void* b : again) NodePool::release(b);
}

TEST(NodePool, TreesBuiltAndDestroyedInThreadsStayIntact) {
  // Each thread builds a tree, checks it and destroys it; nodes freed in one thread are
  // reused by the others.
  auto work = [](int seed, bool* ok) {
    for (int round = 0; round < 3; ++round) {
      TravOcTree tree(0.1);
      for (int i = 0; i < 2000; ++i) {
        const float x = 0.1f * static_cast<float>((i * 37 + seed) % 97);
        const float y = 0.1f * static_cast<float>((i * 11 + seed) % 89);
        TravOcTreeNode* n = tree.updateNode(octomap::point3d(x, y, 0.f), true);
        if (n) n->setScore(0.25f);
      }
      std::size_t scored = 0;
      for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
        scored += it->scoreQuantized() != TravOcTreeNode::kNoScore;
      }
      if (scored == 0 || tree.size() == 0) *ok = false;
    }
  };
  bool ok[3] = {true, true, true};
  std::thread a(work, 1, &ok[0]), b(work, 2, &ok[1]);
  work(3, &ok[2]);
  a.join();
  b.join();
  EXPECT_TRUE(ok[0] && ok[1] && ok[2]);
}

}  // namespace
}  // namespace octotrav
