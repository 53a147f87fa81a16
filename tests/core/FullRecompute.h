#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <sstream>

#include "octree_trav/TraversabilityMap.h"

namespace octotrav::test {

// Every voxel's traversability equal to what a full recomputation of the same tree gives.
inline void expectEqualToFullRecompute(const TraversabilityMap& inc) {
  auto copy = std::make_unique<TravOcTree>(inc.resolution());
  {
    std::stringstream s(std::ios::in | std::ios::out | std::ios::binary);
    inc.tree().write(s);
    auto back = TravOcTree::readStream(s, "copy");
    ASSERT_TRUE(back.isOk()) << back.status().message();
    copy = std::move(back.value());
  }
  TraversabilityMap full(inc.params(), std::move(copy));
  full.recomputeAll();
  std::size_t compared = 0, surface = 0;
  for (auto it = inc.tree().begin_leafs(), end = inc.tree().end_leafs(); it != end; ++it) {
    const TravOcTreeNode* f = full.tree().search(it.getKey(), it.getDepth());
    ASSERT_NE(f, nullptr);
    ASSERT_EQ(it->scoreQuantized(), f->scoreQuantized()) << "t differs";
    const bool same =
        (std::isnan(it->sigma2()) && std::isnan(f->sigma2())) || it->sigma2() == f->sigma2();
    ASSERT_TRUE(same) << "sigma2 " << it->sigma2() << " vs " << f->sigma2();
    ASSERT_EQ(it->flags(), f->flags());
    ++compared;
    if (it->isSurfaceFlag()) ++surface;
  }
  EXPECT_GT(surface, 100u);
  EXPECT_GT(compared, surface);
  // The index's copy of what each node holds, by which an unchanged estimate skips its write.
  std::size_t mirrored = 0;
  inc.index().forEach([&](const IndexedVoxel& v) {
    const TravOcTreeNode* n = inc.tree().search(v.key());
    ASSERT_NE(n, nullptr);
    ASSERT_EQ(v.t_q, n->scoreQuantized());
    ASSERT_EQ(TravOcTreeNode::quantiseSigma2(v.sigma2), n->sigma2Quantized());
    ASSERT_EQ((v.node_bits & IndexedVoxel::kNodeSurface) != 0, n->isSurfaceFlag());
    ASSERT_EQ((v.node_bits & IndexedVoxel::kNodeLocalSupport) != 0,
              (n->flags() & kFlagLocalSupport) != 0);
    ++mirrored;
  });
  EXPECT_GE(mirrored, surface);
}

}  // namespace octotrav::test
