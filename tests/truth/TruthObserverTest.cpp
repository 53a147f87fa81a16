// What the simulated rays observe of the truth: top faces hit within range, drops seen
// through free space below the step limit; never an underside, never beyond the map's range.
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

TEST(TruthObserverTest, ADropIsObservedWhenFreeSpaceIsSeenBelowTheStepLimit) {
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
  // A flat ray over the edge crosses the drop's columns (x 2.0-2.2) at 1.05-1.08 m, within the
  // step limit of the platform's 1 m: as a ray over flat ground between two rings would, so
  // it shows no drop.
  cast(obs, s, Vector3d(0.0, 0.0, 1.45), Vector3d(7.9, 0.05, 0.0));
  obs.finish();
  EXPECT_FALSE(edge.drop_seen);
  // A steep one from over the edge crosses them from 1.05 m down to 0.65 m, below 1 m - h*:
  // ground the robot could step onto would have stopped it.
  cast(obs, s, Vector3d(1.8, 0.05, 1.45), Vector3d(2.525, 0.05, 0.0));
  obs.finish();
  EXPECT_TRUE(edge.drop_seen);
  EXPECT_TRUE(edge.observed());
  // A ray that ends on the platform short of the edge crossed no drop of a cell far from it.
  const TruthCell& far = cellAt(g, -3.05, 3.05, 1.0);
  EXPECT_FALSE(far.drop);
}

TEST(TruthObserverTest, ADropIsSeenFromBelowTooButNotPastARaysEndOrTheRange) {
  const Scene s = ledgeWithDeck();
  GroundTruth g(s, octotrav::RobotParams{}, 0.1, [](double, double) { return true; });
  const TruthCell& edge = cellAt(g, 1.85, 0.05, 1.0);
  ASSERT_TRUE(edge.drop_only);
  {
    // From the floor east of the ledge, a ray at 0.45 m to the platform's side: free space in
    // the drop's columns below the platform's top, from below.
    GroundTruth below(s, octotrav::RobotParams{}, 0.1, [](double, double) { return true; });
    TruthObserver obs(below, *s.solids, 30.0);
    cast(obs, s, Vector3d(3.5, 0.05, 0.45), Vector3d(1.0, 0.05, 0.45));
    obs.finish();
    EXPECT_TRUE(cellAt(below, 1.85, 0.05, 1.0).drop_seen);
  }
  {
    // The same ray ending 0.4 m short of the drop's columns saw none of them; nor does one
    // reaching them only past the map's range (1 m here): its free space is taken up to it.
    GroundTruth g2(s, octotrav::RobotParams{}, 0.1, [](double, double) { return true; });
    TruthObserver obs(g2, *s.solids, 30.0);
    const Vector3d o(3.5, 0.05, 0.45), d(-1, 0, 0);
    obs.ray(o, d, 0.9);  // ends at x 2.6
    TruthObserver short_range(g2, *s.solids, 1.0);
    short_range.ray(o, d, 1.5);  // ends at the side (x 2.0), past the range of 1 m
    obs.finish();
    short_range.finish();
    EXPECT_FALSE(cellAt(g2, 1.85, 0.05, 1.0).drop_seen);
  }
}
