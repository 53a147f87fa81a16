#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#include "octree_trav/TravOcTree.h"

namespace octotrav {
namespace {

// The reader is a separate program that links only the core (OctoMap issues 51, 199, 222:
// a tree type is found only where its registration is linked).
TEST(Registry, SeparateProgramLinkingOnlyTheCoreReadsATravOcTree) {
  TravOcTree tree(0.1);
  tree.updateNode(octomap::point3d(1.f, 2.f, 0.f), true)->setScore(0.25f);
  const std::string path = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") +
                           "/octotrav_registry_" + std::to_string(::getpid()) + ".ot";
  ASSERT_TRUE(tree.writeFileAtomic(path).isOk());
  const std::string cmd = std::string(OCTOTRAV_REGISTRY_READER) + " " + path + " > /dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace octotrav
