// A change's entries (MapUpdate on the wire) are the same answers a query gives for the same
// voxels: the same conversion from an index voxel to an answer, so the same flags. The flags
// of an answer are the documented ones (touched, filled, inferred; docs/cli.md), never the
// map's own bookkeeping bits (surface, seen from below), which once leaked into the entries.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

#include "FloorPatchScan.h"
#include "octree_trav/RobotParams.h"
#include "octree_trav/TravOcTreeNode.h"
#include "server/service/MapService.h"

namespace octotrav::server {
namespace {

using KeyTuple = std::tuple<uint16_t, uint16_t, uint16_t>;
KeyTuple keyOf(const VoxelAnswer& a) { return {a.key[0], a.key[1], a.key[2]}; }

bool sameFloat(float a, float b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

TEST(MapServiceChangeEntries, AreTheAnswersAQueryGivesWithNoBookkeepingFlags) {
  MapService service{RobotParams(), MapServiceConfig()};
  auto change = service.insertScan(test::floorPatch(-1.0, 1.0));
  ASSERT_TRUE(change) << change.status().message();
  auto box = service.queryBox({-5, -5, -5}, {5, 5, 5}, 0, 1000000);
  ASSERT_TRUE(box) << box.status().message();
  std::map<KeyTuple, VoxelAnswer> queried;
  for (const VoxelAnswer& a : box->voxels) queried[keyOf(a)] = a;

  std::size_t found = 0;
  for (const VoxelAnswer& e : change->changed) {
    if (!e.found) continue;
    ++found;
    EXPECT_EQ(e.flags & kFlagSurface, 0) << "surface flag in a change entry";
    EXPECT_EQ(e.flags & kFlagSeenFromBelow, 0);
    EXPECT_EQ(e.flags & ~(kFlagTouched | kFlagFilled | kFlagInferred), 0);
    const auto it = queried.find(keyOf(e));
    ASSERT_NE(it, queried.end()) << "a change entry no box query answers";
    const VoxelAnswer& q = it->second;
    EXPECT_EQ(e.flags, q.flags);
    EXPECT_EQ(e.state, q.state);
    EXPECT_TRUE(sameFloat(e.t, q.t));
    EXPECT_TRUE(sameFloat(e.sigma2, q.sigma2));
    EXPECT_EQ(e.touch_count, q.touch_count);
    EXPECT_EQ(e.x, q.x);
    EXPECT_EQ(e.y, q.y);
    EXPECT_EQ(e.z, q.z);
  }
  // The floor patch's top voxels (1 m x 2 m): hundreds of surface voxels, all of them new.
  EXPECT_GT(found, 500u);
  EXPECT_EQ(found, box->voxels.size());
}

}  // namespace
}  // namespace octotrav::server
