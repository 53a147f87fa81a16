// What the simulated rays observe of the truth: top faces hit within range, drops seen
// through free space; never an underside, never beyond the map's range.
#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/GroundTruth.h"
#include "scenarios/SceneLoader.h"
#include "scenarios/TruthObserver.h"

using namespace octotrav::scenarios;
using Eigen::Vector3d;

namespace {
Scene ledgeWithDeck() {
  // A platform 1 m high ending at x = 2 over the floor, and a steel deck at 3 m over the floor.
  auto s = parseScene(
      "kind: rough\npath: [{x: 0, y: 0, z: 1}, {x: 1, y: 0, z: 1}]\nsolids:\n"
      "  - slab: {x: [-6, 8], y: [-6, 6], top: 0.0, thickness: 0.2}\n"
      "  - box: {min: [-6, -6, 0], max: [2, 6, 1], surface: floor}\n"
      "  - slab: {x: [4, 7], y: [-2, 2], top: 3.0, thickness: 0.05, surface: deck}\n",
      "observe.yaml");
  EXPECT_TRUE(s.isOk()) << s.status().message();
  return std::move(*s);
}

const TruthCell& cellAt(const GroundTruth& g, double x, double y, double z) {
  const int k = g.columnIndex(static_cast<int>(std::floor(x / g.resolution())),
                              static_cast<int>(std::floor(y / g.resolution())));
  std::size_t best = g.firstCell(k);
  for (std::size_t q = g.firstCell(k); q < g.firstCell(k) + g.cellCount(k); ++q) {
    if (std::abs(g.cells()[q].z - z) < std::abs(g.cells()[best].z - z)) best = q;
  }
  return g.cells()[best];
}

// Casts a ray from o towards the point p through the scene, as the sensor would.
void cast(TruthObserver& obs, const Scene& s, const Vector3d& o, const Vector3d& p) {
  const Vector3d d = (p - o).normalized();
  double t = -1;
  if (!s.solids->castRay(o, d, 100.0, t)) t = -1;
  obs.ray(o, d, t);
}
}  // namespace

TEST(TruthObserverTest, ATopFaceHitIsGroundSeenAnUndersideHitIsNot) {
  const Scene s = ledgeWithDeck();
  GroundTruth g(s, octotrav::RobotParams{}, 0.1, [](double, double) { return true; });
  TruthObserver obs(g, *s.solids, 30.0);
  // From the floor up at the deck's underside, then from above down on its top.
  cast(obs, s, Vector3d(5.0, 0.0, 0.45), Vector3d(5.55, 0.05, 2.95));
  EXPECT_FALSE(cellAt(g, 5.55, 0.05, 3.0).ground_seen);
  cast(obs, s, Vector3d(5.0, 0.0, 3.45), Vector3d(5.55, 0.05, 3.0));
  obs.finish();
  EXPECT_TRUE(cellAt(g, 5.55, 0.05, 3.0).ground_seen);
  EXPECT_TRUE(cellAt(g, 5.55, 0.05, 3.0).observed());
  EXPECT_FALSE(cellAt(g, 5.55, 0.05, 0.0).ground_seen) << "the floor under it was not hit";
}

TEST(TruthObserverTest, AnEndBeyondTheMapsRangeIsNotSeen) {
  const Scene s = ledgeWithDeck();
  GroundTruth g(s, octotrav::RobotParams{}, 0.1, [](double, double) { return true; });
  TruthObserver obs(g, *s.solids, 2.0);
  cast(obs, s, Vector3d(-3.0, 0.0, 1.45), Vector3d(-0.05, 0.05, 1.0));  // 3 m away
  obs.finish();
  EXPECT_FALSE(cellAt(g, -0.05, 0.05, 1.0).ground_seen);
}

TEST(TruthObserverTest, ADropIsObservedWhenFreeSpaceIsSeenWhereItsGroundWouldBe) {
  const Scene s = ledgeWithDeck();
  GroundTruth g(s, octotrav::RobotParams{}, 0.1, [](double, double) { return true; });
  const TruthCell& edge = cellAt(g, 1.85, 0.05, 1.0);
  ASSERT_TRUE(edge.drop_only);
  TruthObserver obs(g, *s.solids, 30.0);
  // Its ground is hit, but nothing has passed over the drop yet: not observed.
  cast(obs, s, Vector3d(0.0, 0.0, 1.45), Vector3d(1.85, 0.05, 1.0));
  obs.finish();
  EXPECT_TRUE(edge.ground_seen);
  EXPECT_FALSE(edge.observed());
  // A steep ray over the edge passes the drop's columns below the step limit: nothing seen.
  TruthObserver obs2(g, *s.solids, 30.0);
  cast(obs2, s, Vector3d(0.0, 0.0, 1.45), Vector3d(3.5, 0.05, 0.0));
  obs2.finish();
  EXPECT_FALSE(edge.drop_seen);
  // A flat one crosses them within the step limit of the platform's height, in free space.
  cast(obs2, s, Vector3d(0.0, 0.0, 1.45), Vector3d(7.9, 0.05, 0.0));
  obs2.finish();
  EXPECT_TRUE(edge.drop_seen);
  EXPECT_TRUE(edge.observed());
  // A ray that ends on the platform short of the edge crossed no drop of a cell far from it.
  const TruthCell& far = cellAt(g, -3.05, 3.05, 1.0);
  EXPECT_FALSE(far.drop);
}
