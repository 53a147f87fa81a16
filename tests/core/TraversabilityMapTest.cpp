#include "octree_trav/TraversabilityMap.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>

#include "MapTestUtils.h"

namespace octotrav {
namespace {

using test::addEndpoints;
using test::boxSurface;
using test::sampleSurface;
using test::testParams;

std::string tempPath(const std::string& name) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir ? dir : "/tmp") + "/octotrav_map_" + std::to_string(::getpid()) + "_" +
         name;
}

TEST(TraversabilityMap, BadParamsAreRefusedWithTheKey) {
  RobotParams p;
  p.weight_step = 0.5;
  try {
    TraversabilityMap map(p);
    FAIL() << "accepted weights that do not sum to 1";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sum to 1"), std::string::npos) << e.what();
  }
  RobotParams q;
  q.footprint_radius_m = -0.3;
  EXPECT_NE(q.validate().message().find("footprint_radius_m"), std::string::npos);
}

TEST(TraversabilityMap, BadScanInputIsDroppedCountedOrRefused) {
  TraversabilityMap map(testParams(0.1));
  octomap::Pointcloud pc;
  pc.push_back(1.f, 0.f, -0.5f);
  pc.push_back(std::nanf(""), 0.f, 0.f);
  pc.push_back(0.f, std::numeric_limits<float>::infinity(), 0.f);
  pc.push_back(0.f, 0.f, 0.f);     // no return
  pc.push_back(1e7f, 0.f, 0.f);    // outside the octree
  pc.push_back(50.f, 0.f, -0.5f);  // beyond max range: free ray only
  auto r = map.insertScan(pc, octomap::pose6d(0, 0, 0, 0, 0, 0));
  ASSERT_TRUE(r.isOk()) << r.status().message();
  EXPECT_EQ(r->points_in, 6u);
  EXPECT_EQ(r->dropped_nonfinite, 2u);
  EXPECT_EQ(r->dropped_no_return, 1u);
  EXPECT_EQ(r->refused_out_of_range, 1u);
  EXPECT_EQ(r->beyond_max_range, 1u);
  EXPECT_EQ(r->points_used, 2u);

  const auto size_before = map.tree().size();
  const auto rev_before = map.revision();
  octomap::pose6d bad(0, 0, 0, 0, 0, 0);
  bad.rot() = octomath::Quaternion(0.5f, 0.f, 0.f, 0.f);  // not unit
  auto rb = map.insertScan(pc, bad);
  ASSERT_FALSE(rb.isOk());
  EXPECT_NE(rb.status().message().find("unit quaternion"), std::string::npos);
  auto ro = map.insertScanWorld(pc, octomap::point3d(1e7f, 0.f, 0.f));
  ASSERT_FALSE(ro.isOk());
  EXPECT_NE(ro.status().message().find("outside the octree"), std::string::npos);
  EXPECT_EQ(map.tree().size(), size_before);
  EXPECT_EQ(map.revision(), rev_before);
}

TEST(TraversabilityMap, QueryAnswersTheNearestSurfaceVoxelOfTheColumn) {
  TraversabilityMap map(testParams());
  addEndpoints(map, sampleSurface(-2, 2, -2, 2, 0.025, [](double, double) { return 0.012; }));
  addEndpoints(map, sampleSurface(-2, 2, -2, 2, 0.025, [](double, double) { return 3.012; }));
  EXPECT_NEAR(map.query(0.1, 0.1, 0.3).z, 0.025, 1e-6);
  EXPECT_NEAR(map.query(0.1, 0.1, 2.8).z, 3.025, 1e-6);
  // Out of reach of both floors (more than the clearance away): nothing answers.
  const VoxelAnswer none = map.query(0.1, 0.1, 1.5);
  EXPECT_FALSE(none.found);
  EXPECT_EQ(none.state, TravState::kUnknown);
  EXPECT_DOUBLE_EQ(none.z, 1.5);
  EXPECT_TRUE(std::isnan(none.t));
  EXPECT_FALSE(map.queryChecked(std::nan(""), 0, 0).isOk());
  EXPECT_EQ(map.queryChecked(1e9, 0, 0).status().code(), StatusCode::kOutOfRange);
  EXPECT_EQ(map.column(0.1, 0.1).size(), 2u);
  const auto box = map.box(octomap::point3d(-0.2f, -0.2f, -1.f), octomap::point3d(0.2f, 0.2f, 4.f));
  EXPECT_EQ(box.size(), 2u * 8 * 8);
}

TEST(TraversabilityMap, ProjectionHasOccupancyGridValues) {
  TraversabilityMap map(testParams());
  addEndpoints(map, sampleSurface(-2, 2, -2, 2, 0.025, [](double, double) { return 0.012; }));
  addEndpoints(map, boxSurface(-0.5, 0.5, -0.5, 0.5, 0.26, 0.29, 0.025));
  const Grid2D g = map.project(0.0);
  ASSERT_GT(g.width, 70u);
  ASSERT_EQ(g.data.size(), static_cast<std::size_t>(g.width) * g.rows);
  auto at = [&](double x, double y) {
    const int cx = static_cast<int>(std::floor((x - g.origin_x) / g.resolution));
    const int cy = static_cast<int>(std::floor((y - g.origin_y) / g.resolution));
    return g.data[static_cast<std::size_t>(cy) * g.width + cx];
  };
  EXPECT_EQ(at(0.0, 0.0), 100);  // under the table
  EXPECT_GE(at(-1.5, -1.5), 0);  // open floor: round(100 t)
  EXPECT_LT(at(-1.5, -1.5), 10);
  EXPECT_EQ(at(-1.99, 1.99), -1);      // the map's edge: unknown
  const Grid2D up = map.project(3.0);  // no floor near 3 m: nothing
  for (int8_t v : up.data) EXPECT_EQ(v, -1);
}

TEST(TraversabilityMap, SaveAndLoadKeepTheMap) {
  TraversabilityMap map(testParams());
  addEndpoints(map, sampleSurface(-1, 1, -1, 1, 0.025, [](double, double) { return 0.012; }));
  const std::string path = tempPath("saved.ot");
  ASSERT_TRUE(map.save(path).isOk());
  auto back = TraversabilityMap::load(path, testParams());
  ASSERT_TRUE(back.isOk()) << back.status().message();
  const VoxelAnswer a = map.query(0, 0, 0), b = (*back)->query(0, 0, 0);
  EXPECT_EQ(a.state, b.state);
  EXPECT_EQ(a.t, b.t);
  EXPECT_EQ(a.sigma2, b.sigma2);
  EXPECT_EQ(map.counts().surface_voxels, (*back)->counts().surface_voxels);
  std::remove(path.c_str());
}

TEST(TraversabilityMap, TouchesMarkFillAndLowerTheVariance) {
  RobotParams p = testParams();
  TraversabilityMap map(p);
  addEndpoints(map, sampleSurface(-2, 2, -2, 2, 0.025,
                                  [](double x, double) { return x < 0.5 ? 0.012 : 0.012; }));
  const VoxelAnswer before = map.query(0.1, 0.1, 0.0);
  auto r = map.applyTouches({{0.1, 0.1, 0.03, 100.0}});
  ASSERT_TRUE(r.isOk());
  EXPECT_EQ(r->touched, 1u);
  const VoxelAnswer after = map.query(0.1, 0.1, 0.0);
  EXPECT_TRUE(after.flags & kFlagTouched);
  EXPECT_EQ(after.touch_count, 1);
  const double expect = 1.0 / (1.0 / before.sigma2 + 1.0 / p.tactile_variance);
  EXPECT_NEAR(after.sigma2, expect, 1e-6);
  EXPECT_LE(after.t, before.t);
  // A contact where the LiDAR saw nothing fills in a surface voxel at the contact height.
  auto f = map.applyTouches({{5.0, 5.0, 0.01, 101.0}});
  ASSERT_TRUE(f.isOk());
  EXPECT_EQ(f->filled, 1u);
  const VoxelAnswer filled = map.query(5.0, 5.0, 0.0);
  ASSERT_TRUE(filled.found);
  EXPECT_TRUE(filled.flags & kFlagFilled);
  EXPECT_TRUE(filled.flags & kFlagTouched);
  auto bad = map.applyTouches({{std::nan(""), 0, 0, 1.0}});
  EXPECT_EQ(bad->refused, 1u);
}

}  // namespace
}  // namespace octotrav
