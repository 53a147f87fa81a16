// A separate small program that links only the core: reads a .ot with OctoMap's own
// AbstractOcTree::read and checks that it comes back as a TravOcTree. Exit 0 when it does.
#include <octomap/AbstractOcTree.h>

#include <cstdio>
#include <memory>

#include "octree_trav/TravOcTree.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s MAP.ot\n", argv[0]);
    return 2;
  }
  std::unique_ptr<octomap::AbstractOcTree> tree(octomap::AbstractOcTree::read(argv[1]));
  if (!tree) {
    std::fprintf(stderr, "AbstractOcTree::read returned nothing\n");
    return 1;
  }
  auto* trav = dynamic_cast<octotrav::TravOcTree*>(tree.get());
  if (!trav) {
    std::fprintf(stderr, "tree type %s is not a TravOcTree\n", tree->getTreeType().c_str());
    return 1;
  }
  std::printf("%s %zu\n", trav->getTreeType().c_str(), trav->size());
  return 0;
}
