#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "octree_trav/TravOcTreeNode.h"
#include "server/ros2/Floors.h"
#include "server/ros2/GridMessage.h"
#include "server/ros2/SurfaceMarkers.h"

namespace octotrav::ros2 {
namespace {

TEST(Floors, ParsesNamesAndHeights) {
  auto r = parseFloors("ground:0,deck_2:3.25,cellar:-2.5");
  ASSERT_TRUE(r) << r.status().message();
  ASSERT_EQ(r->size(), 3u);
  EXPECT_EQ((*r)[0].name, "ground");
  EXPECT_EQ((*r)[0].height, 0.0);
  EXPECT_EQ((*r)[1].name, "deck_2");
  EXPECT_EQ((*r)[1].height, 3.25);
  EXPECT_EQ((*r)[2].height, -2.5);
}

TEST(Floors, BadListsAreRefusedNamingThePart) {
  for (const char* bad : {"", "ground", "ground:", ":1", "gr-ound:1", "2nd:1", "a:1,a:2", "a:x",
                          "a:1,", "a:nan", "a:inf", "a:1.5m"}) {
    auto r = parseFloors(bad);
    EXPECT_FALSE(r) << bad;
    if (!r) {
      EXPECT_EQ(r.status().message().rfind("--floors: ", 0), 0u) << r.status().message();
    }
  }
}

TEST(OccupancyGridContent, MetadataAndCellsComeFromTheProjection) {
  Grid2D g;
  g.origin_x = -1.5;
  g.origin_y = 2.0;
  g.height = 0.75;
  g.resolution = 0.1;
  g.width = 3;
  g.rows = 2;
  g.data = {-1, 0, 12, 100, 55, -1};
  const OccupancyGridOut o = toOccupancyGrid(g);
  EXPECT_FLOAT_EQ(o.resolution, 0.1f);
  EXPECT_EQ(o.width, 3u);
  EXPECT_EQ(o.height, 2u);
  EXPECT_EQ(o.origin_x, -1.5);
  EXPECT_EQ(o.origin_y, 2.0);
  EXPECT_EQ(o.origin_z, 0.75);
  ASSERT_EQ(o.data, &g.data);
}

TEST(SurfaceMarkers, ColourRunsFromGreenToRedAndGreyForUnknown) {
  const Rgba g = costColor(0.f, TravState::kTraversable);
  EXPECT_FLOAT_EQ(g.r, 0.f);
  EXPECT_FLOAT_EQ(g.g, 1.f);
  const Rgba y = costColor(0.5f, TravState::kTraversable);
  EXPECT_FLOAT_EQ(y.r, 1.f);
  EXPECT_FLOAT_EQ(y.g, 1.f);
  const Rgba r = costColor(1.f, TravState::kNonTraversable);
  EXPECT_FLOAT_EQ(r.r, 1.f);
  EXPECT_FLOAT_EQ(r.g, 0.f);
  const Rgba q = costColor(0.25f, TravState::kTraversable);
  EXPECT_FLOAT_EQ(q.r, 0.5f);
  EXPECT_FLOAT_EQ(q.g, 1.f);
  const Rgba u = costColor(0.1f, TravState::kUnknown);
  EXPECT_FLOAT_EQ(u.r, 0.5f);
  EXPECT_FLOAT_EQ(u.g, 0.5f);
  EXPECT_FLOAT_EQ(u.b, 0.5f);
  EXPECT_FLOAT_EQ(costColor(std::numeric_limits<float>::quiet_NaN(), TravState::kTraversable).b,
                  0.5f);
}

VoxelAnswer voxel(double x, float t, TravState s, uint8_t flags = 0) {
  VoxelAnswer v;
  v.found = true;
  v.x = x;
  v.y = 1.0;
  v.z = 0.05;
  v.t = t;
  v.sigma2 = 0.01f;
  v.state = s;
  v.flags = flags;
  return v;
}

TEST(SurfaceMarkers, SurfaceCubesAndTouchedPlates) {
  std::vector<VoxelAnswer> vs = {voxel(0.05, 0.f, TravState::kTraversable),
                                 voxel(0.15, 1.f, TravState::kNonTraversable, kFlagTouched),
                                 VoxelAnswer{},  // not found: no surface voxel, skipped
                                 voxel(0.25, 0.3f, TravState::kUnknown)};
  const SurfaceMarkers m = buildSurfaceMarkers(vs, 0.1, 100);
  EXPECT_EQ(m.total, 3u);
  ASSERT_EQ(m.surface.points.size(), 3u);
  ASSERT_EQ(m.surface.colors.size(), 3u);
  EXPECT_EQ(m.surface.points[1][0], 0.15);
  EXPECT_FLOAT_EQ(m.surface.colors[1].r, 1.f);
  EXPECT_FLOAT_EQ(m.surface.colors[2].b, 0.5f);
  EXPECT_DOUBLE_EQ(m.surface.scale[2], 0.1);
  EXPECT_NE(m.surface.ns, m.touched.ns);
  ASSERT_EQ(m.touched.points.size(), 1u);
  EXPECT_EQ(m.touched.points[0][0], 0.15);
  EXPECT_NEAR(m.touched.points[0][2], 0.05 + 0.0625, 1e-12);  // on the top face
  EXPECT_DOUBLE_EQ(m.touched.scale[2], 0.025);

  EXPECT_EQ(m.surface.ns, "octotrav_surface");
  EXPECT_EQ(m.touched.ns, "octotrav_touched");
  EXPECT_NE(m.surface.id, m.touched.id);
  // An empty map's markers name the same (ns, id), so that their deletes remove the old ones.
  const SurfaceMarkers none = buildSurfaceMarkers({}, 0.1, 100);
  EXPECT_EQ(none.surface.ns, m.surface.ns);
  EXPECT_EQ(none.touched.id, m.touched.id);
  EXPECT_TRUE(none.surface.points.empty());
  EXPECT_EQ(SurfaceMarkers{}.touched.ns, m.touched.ns);

  const SurfaceMarkers capped = buildSurfaceMarkers(vs, 0.1, 2);
  EXPECT_EQ(capped.total, 3u);
  EXPECT_EQ(capped.surface.points.size(), 2u);
}

}  // namespace
}  // namespace octotrav::ros2
