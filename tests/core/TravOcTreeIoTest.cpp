#include <gtest/gtest.h>
#include <octomap/octomap.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>

#include "octree_trav/TravOcTree.h"

namespace octotrav {
namespace {

std::string tempPath(const std::string& name) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir ? dir : "/tmp") + "/octotrav_core_" + std::to_string(::getpid()) + "_" +
         name;
}

// A tree with varied payload on every kind of node.
std::unique_ptr<TravOcTree> makeTree() {
  auto tree = std::make_unique<TravOcTree>(0.05);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-2.f, 2.f);
  for (int i = 0; i < 3000; ++i) {
    octomap::point3d p(u(rng), u(rng), 0.2f * u(rng));
    TravOcTreeNode* n = tree->updateNode(p, i % 3 != 0);
    n = tree->search(p);
    if (i % 3 != 0) {
      n->addHeightSample(p.z());
      n->setScore(std::fabs(u(rng)) / 2.f);
      n->setSigma2(0.001f * (i % 17));
      n->setFlags(kFlagSurface);
      if (i % 5 == 0) tree->touch(tree->coordToKey(p), 1000.0 + i);
    }
  }
  return tree;
}

std::string serialise(const TravOcTree& t) {
  std::ostringstream s(std::ios::binary);
  t.write(s);
  return s.str();
}

TEST(TravOcTreeIo, RoundTripKeepsEveryFieldOfEveryNode) {
  auto tree = makeTree();
  const std::string path = tempPath("roundtrip.ot");
  ASSERT_TRUE(tree->writeFileAtomic(path).isOk());
  auto back = TravOcTree::readFile(path);
  ASSERT_TRUE(back.isOk()) << back.status().message();
  const TravOcTree& b = *back.value();
  EXPECT_EQ(b.size(), tree->size());
  EXPECT_DOUBLE_EQ(b.getResolution(), tree->getResolution());
  std::size_t compared = 0;
  EXPECT_TRUE(*b.getRoot() == *tree->getRoot());
  ++compared;
  for (auto it = tree->begin_tree(), end = tree->end_tree(); it != end; ++it) {
    if (it.getDepth() == 0) continue;  // search() reads depth 0 as "full depth"
    const TravOcTreeNode* other = b.search(it.getKey(), it.getDepth());
    ASSERT_NE(other, nullptr);
    EXPECT_TRUE(*other == *it) << "node differs at depth " << it.getDepth();
    if (it.getDepth() == tree->getTreeDepth()) {
      EXPECT_EQ(b.lastTouchSeconds(it.getKey()), tree->lastTouchSeconds(it.getKey()));
    }
    ++compared;
  }
  EXPECT_EQ(compared, tree->size());
  std::remove(path.c_str());
}

TEST(TravOcTreeIo, TheFileIsTheSerialisedBytesAcrossWriteChunks) {
  // More than one write chunk of nodes, with touches, written and mapped back.
  auto tree = std::make_unique<TravOcTree>(0.02);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-3.f, 3.f);
  for (int i = 0; i < 60000; ++i) {
    octomap::point3d p(u(rng), u(rng), 0.1f * u(rng));
    tree->updateNode(p, true);
    TravOcTreeNode* n = tree->search(p);
    n->addHeightSample(p.z());
    n->setSigma2(0.0003f * (i % 29));
    if (i % 7 == 0) tree->touch(tree->coordToKey(p), 2000.0 + i);
  }
  const std::string bytes = tree->serialize();
  ASSERT_GT(bytes.size(), 2 * TravOcTree::kWriteChunkBytes);
  const std::string path = tempPath("chunks.ot");
  ASSERT_TRUE(tree->writeFileAtomic(path).isOk());
  std::ifstream f(path, std::ios::binary);
  const std::string file((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_TRUE(file == bytes);
  std::ostringstream s(std::ios::binary);
  tree->write(s);  // OctoMap's own writer, through our writeData
  EXPECT_TRUE(s.str() == bytes);
  auto back = TravOcTree::readFile(path);
  ASSERT_TRUE(back.isOk()) << back.status().message();
  EXPECT_TRUE(back.value()->serialize() == bytes);
  std::remove(path.c_str());
}

TEST(TravOcTreeIo, AbstractOcTreeReadReturnsTravOcTree) {
  auto tree = makeTree();
  std::istringstream s(serialise(*tree));
  std::unique_ptr<octomap::AbstractOcTree> a(octomap::AbstractOcTree::read(s));
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->getTreeType(), "TravOcTree");
  auto* t = dynamic_cast<TravOcTree*>(a.get());
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->size(), tree->size());
}

TEST(TravOcTreeIo, TruncatedFileIsRefusedWithAMessage) {
  auto tree = makeTree();
  const std::string full = serialise(*tree);
  for (std::size_t cut : {full.size() - 1, full.size() - 30, full.size() / 2, std::size_t{80}}) {
    std::istringstream s(full.substr(0, cut));
    auto r = TravOcTree::readStream(s, "cut.ot");
    ASSERT_FALSE(r.isOk()) << "cut at " << cut;
    EXPECT_NE(r.status().message().find("cut.ot"), std::string::npos) << r.status().message();
  }
  std::istringstream s(full.substr(0, full.size() / 2));
  auto r = TravOcTree::readStream(s, "half.ot");
  EXPECT_NE(r.status().message().find("truncated"), std::string::npos) << r.status().message();
}

TEST(TravOcTreeIo, BadResolutionTrailingGarbageAndWrongTypeAreRefused) {
  auto tree = makeTree();
  const std::string full = serialise(*tree);
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string s = full;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  for (const std::string res : {"res -0.05", "res nan", "res 0", "res inf", "res abc"}) {
    std::istringstream s(replace("res 0.05", res));
    auto r = TravOcTree::readStream(s, "res.ot");
    ASSERT_FALSE(r.isOk()) << res;
    EXPECT_NE(r.status().message().find("resolution"), std::string::npos) << r.status().message();
  }
  {
    std::istringstream s(full + "garbage");
    auto r = TravOcTree::readStream(s, "trail.ot");
    ASSERT_FALSE(r.isOk());
    EXPECT_NE(r.status().message().find("trailing"), std::string::npos) << r.status().message();
  }
  {
    std::istringstream s(replace("id TravOcTree", "id OcTree"));
    auto r = TravOcTree::readStream(s, "type.ot");
    ASSERT_FALSE(r.isOk());
    EXPECT_NE(r.status().message().find("'OcTree', expected 'TravOcTree'"), std::string::npos)
        << r.status().message();
  }
  {
    std::istringstream s("not a map at all\n\x01\x02");
    auto r = TravOcTree::readStream(s, "junk.ot");
    ASSERT_FALSE(r.isOk());
    EXPECT_NE(r.status().message().find("not an OctoMap"), std::string::npos);
  }
}

TEST(TravOcTreeIo, RandomGarbageAfterTheHeaderNeverCrashesOrHangs) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    std::string data = "# Octomap OcTree file\nid TravOcTree\nsize 100000\nres 0.1\ndata\n";
    const int n = 1 + static_cast<int>(rng() % 4000);
    for (int i = 0; i < n; ++i) data.push_back(static_cast<char>(rng() & 0xFF));
    std::istringstream s(data);
    auto r = TravOcTree::readStream(s, "garbage.ot");
    EXPECT_FALSE(r.isOk());
  }
}

TEST(TravOcTreeIo, MissingFileIsNotFound) {
  auto r = TravOcTree::readFile(tempPath("does_not_exist.ot"));
  ASSERT_FALSE(r.isOk());
  EXPECT_EQ(r.status().code(), StatusCode::kNotFound);
}

TEST(TravOcTreeIo, AnEmptyFileOrAFolderIsRefused) {
  // Neither can be mapped: read through a stream, refused all the same.
  const std::string path = tempPath("empty.ot");
  { std::ofstream f(path, std::ios::binary); }
  auto r = TravOcTree::readFile(path);
  ASSERT_FALSE(r.isOk());
  EXPECT_NE(r.status().message().find("not an OctoMap .ot file"), std::string::npos)
      << r.status().message();
  std::remove(path.c_str());
  const char* dir = std::getenv("TMPDIR");
  EXPECT_FALSE(TravOcTree::readFile(dir ? dir : "/tmp").isOk());
}

TEST(TravOcTreeIo, AtomicWriteLeavesNoTemporaryAndReplacesOldFile) {
  auto tree = makeTree();
  const std::string path = tempPath("atomic.ot");
  { std::ofstream(path) << "old"; }
  ASSERT_TRUE(tree->writeFileAtomic(path).isOk());
  EXPECT_TRUE(TravOcTree::readFile(path).isOk());
  const std::filesystem::path written(path);
  for (const auto& e : std::filesystem::directory_iterator(written.parent_path())) {
    EXPECT_NE(e.path().filename().string().rfind(written.filename().string() + ".tmp", 0), 0u)
        << "left behind: " << e.path();
  }
  EXPECT_FALSE(tree->writeFileAtomic("/nonexistent_dir_octotrav/x.ot").isOk());
  std::remove(path.c_str());
}

TEST(TravOcTreePruning, FreeSpaceMergesSurfaceDataNever) {
  TravOcTree tree(0.1);
  // 8 free siblings with equal log-odds: merge.
  for (int x = 0; x < 2; ++x)
    for (int y = 0; y < 2; ++y)
      for (int z = 0; z < 2; ++z) tree.updateNode(octomap::OcTreeKey(x, y, z), false);
  tree.prune();
  EXPECT_EQ(tree.search(octomap::OcTreeKey(0, 0, 0))->getValue(),
            tree.search(octomap::OcTreeKey(1, 1, 1))->getValue());
  const std::size_t pruned_leaves = tree.getNumLeafNodes();
  // 8 occupied siblings with equal log-odds but different scores: never merged.
  TravOcTree t2(0.1);
  for (int x = 0; x < 2; ++x)
    for (int y = 0; y < 2; ++y)
      for (int z = 0; z < 2; ++z) {
        const octomap::OcTreeKey k(100 + x, 100 + y, 100 + z);
        t2.updateNode(k, true);
        t2.search(k)->setScore(0.1f * (x + 2 * y + 4 * z));
      }
  t2.prune();
  EXPECT_EQ(t2.getNumLeafNodes(), 8u);
  // Equal log-odds, equal scores: still kept apart, a scored voxel is never merged.
  TravOcTree t3(0.1);
  for (int x = 0; x < 2; ++x)
    for (int y = 0; y < 2; ++y)
      for (int z = 0; z < 2; ++z) {
        const octomap::OcTreeKey k(100 + x, 100 + y, 100 + z);
        t3.updateNode(k, true);
        t3.search(k)->setScore(0.5f);
      }
  t3.prune();
  EXPECT_EQ(t3.getNumLeafNodes(), 8u);
  EXPECT_LT(pruned_leaves, 8u);
}

}  // namespace
}  // namespace octotrav
