// The truth's definitions on small scenes: ground within the step limit, drops, faces, the
// plane, clearance, tops only, kinds of surface.
#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/GroundTruth.h"
#include "scenarios/SceneLoader.h"

using namespace octotrav::scenarios;
using octotrav::RobotParams;
using octotrav::TravState;

namespace {
Scene sceneWith(const std::string& solids, const std::string& floor =
                                               "  - slab: {x: [-6, 6], y: [-6, 6], top: 0.0, "
                                               "thickness: 0.2}\n") {
  auto s = parseScene(
      "kind: rough\npath: [{x: 0, y: 0, z: 0}, {x: 1, y: 0, z: 0}]\nsolids:\n" + floor + solids,
      "truth.yaml");
  EXPECT_TRUE(s.isOk()) << s.status().message();
  return std::move(*s);
}

GroundTruth truthOf(const Scene& s, double res = 0.1) {
  return GroundTruth(s, RobotParams{}, res,
                     [](double x, double y) { return std::abs(x) < 4.5 && std::abs(y) < 4.5; });
}

// The cell of the column holding (x, y) whose ground is nearest to z.
const TruthCell* cellAt(const GroundTruth& g, double x, double y, double z) {
  const int k = g.columnIndex(static_cast<int>(std::floor(x / g.resolution())),
                              static_cast<int>(std::floor(y / g.resolution())));
  if (k < 0) return nullptr;
  const TruthCell* best = nullptr;
  for (std::size_t q = g.firstCell(k); q < g.firstCell(k) + g.cellCount(k); ++q) {
    const TruthCell& c = g.cells()[q];
    if (!best || std::abs(c.z - z) < std::abs(best->z - z)) best = &c;
  }
  return best;
}
}  // namespace

TEST(TruthDefinitionTest, AnEdgeOverADropIsAHazardOfItsDropAlone) {
  // A platform 1 m high ending at x = 2: within the footprint radius (0.35 m) of its edge the
  // footprint has no ground within the step limit.
  const GroundTruth g =
      truthOf(sceneWith("  - box: {min: [-6, -6, 0], max: [2, 6, 1], surface: floor}\n"));
  const TruthCell* edge = cellAt(g, 1.85, 0.05, 1.0);
  ASSERT_NE(edge, nullptr);
  EXPECT_TRUE(edge->drop);
  EXPECT_TRUE(edge->drop_only) << "flat ground: the drop alone makes it a hazard";
  EXPECT_FALSE(edge->blocked);
  EXPECT_EQ(edge->state, TravState::kNonTraversable);
  EXPECT_FLOAT_EQ(edge->t, 1.f);
  const TruthCell* inside = cellAt(g, 1.45, 0.05, 1.0);
  EXPECT_EQ(inside->state, TravState::kTraversable) << "0.55 m from the edge";
  EXPECT_FALSE(inside->drop);
  // Below the edge, the platform's side is a wall: blocked, not a drop.
  const TruthCell* below = cellAt(g, 2.15, 0.05, 0.0);
  EXPECT_TRUE(below->blocked);
  EXPECT_FALSE(below->drop_only);
}

TEST(TruthDefinitionTest, AHoleInASlabIsADropForEveryCellWithinTheRadius) {
  const GroundTruth g = truthOf(sceneWith(
      "",
      "  - slab: {x: [-6, 6], y: [-6, 6], top: 0.0, thickness: 0.2, holes: [{x: [-0.5, 0.5], "
      "y: [-0.5, 0.5]}]}\n"));
  EXPECT_EQ(cellAt(g, 0.75, 0.05, 0.0)->state, TravState::kNonTraversable);
  EXPECT_TRUE(cellAt(g, 0.75, 0.05, 0.0)->drop_only);
  EXPECT_EQ(cellAt(g, 0.95, 0.05, 0.0)->state, TravState::kTraversable);
  EXPECT_TRUE(g.tops(0, 0).empty()) << "nothing under the hole";
}

TEST(TruthDefinitionTest, AFaceSeenOnlyFromBelowIsNeverGround) {
  // A steel deck 0.05 m thick at 2 m: its column has two tops, the floor and the deck's top;
  // its underside, 0.05 m from the top, is no cell and no ground of the deck's footprint.
  const GroundTruth g = truthOf(
      sceneWith("  - slab: {x: [-3, 3], y: [-3, 3], top: 2.0, thickness: 0.05, surface: deck}\n"));
  const auto& tops = g.tops(0, 0);
  ASSERT_EQ(tops.size(), 2u);
  EXPECT_FLOAT_EQ(tops[0], 0.f);
  EXPECT_FLOAT_EQ(tops[1], 2.f);
  const TruthCell* deck = cellAt(g, 0.05, 0.05, 2.0);
  EXPECT_EQ(deck->state, TravState::kTraversable);
  EXPECT_EQ(deck->surface, SurfaceKind::kDeck);
  EXPECT_EQ(deck->kind, SurfaceKind::kDeck);
  const TruthCell* under = cellAt(g, 0.05, 0.05, 0.0);
  EXPECT_EQ(under->state, TravState::kTraversable) << "1.95 m free: above the clearance";
  EXPECT_EQ(under->kind, SurfaceKind::kFloor);
  EXPECT_EQ(cellAt(g, 2.85, 0.05, 2.0)->state, TravState::kNonTraversable) << "its edge";
}

TEST(TruthDefinitionTest, StepsAreFacesAndRampsAreSlopes) {
  // A 5 cm kerb, a 15 cm step, a 20 deg ramp (0.36 m per metre, no face anywhere).
  const GroundTruth g =
      truthOf(sceneWith("  - box: {min: [-4, -4, 0], max: [-1, -3, 0.05]}\n"
                        "  - box: {min: [-4, 3, 0], max: [4, 4, 0.15], surface: floor}\n"
                        "  - ramp: {foot: [1, -2, 0], length: 2, width: 2, angle_deg: 20}\n"));
  const TruthCell* kerb = cellAt(g, -2.55, -3.15, 0.0);
  EXPECT_FLOAT_EQ(kerb->step_m, 0.f) << "at 0.1 m a rise of 5 cm between columns is a slope";
  EXPECT_EQ(kerb->state, TravState::kTraversable) << "t " << kerb->t;
  const GroundTruth fine =
      truthOf(sceneWith("  - box: {min: [-4, -4, 0], max: [-1, -3, 0.05]}\n"), 0.05);
  const TruthCell* kerb_fine = cellAt(fine, -2.525, -3.125, 0.0);
  EXPECT_NEAR(kerb_fine->step_m, 0.05, 1e-6) << "at 0.05 m it is a face";
  EXPECT_EQ(kerb_fine->state, TravState::kTraversable) << "t " << kerb_fine->t;
  const TruthCell* step = cellAt(g, 0.05, 2.95, 0.0);
  EXPECT_NEAR(step->step_m, 0.15, 1e-6);
  // 0.4 * 0.75 for the face and the plane across it (about 20 deg and 3 cm of roughness).
  EXPECT_EQ(step->state, TravState::kNonTraversable) << "t " << step->t;
  const TruthCell* ramp = cellAt(g, 2.05, -1.95, 1.05 * std::tan(20 * M_PI / 180));
  EXPECT_FLOAT_EQ(ramp->step_m, 0.f);
  EXPECT_NEAR(ramp->slope_rad, 20 * M_PI / 180, 1e-4);
  EXPECT_NEAR(ramp->roughness_m, 0.0, 1e-4);
  EXPECT_NEAR(ramp->t, 0.4 * 20.0 / 30.0, 1e-3);
  EXPECT_EQ(ramp->kind, SurfaceKind::kRamp);
  EXPECT_EQ(cellAt(g, 2.05, -1.05, 1.05 * std::tan(20 * M_PI / 180))->state,
            TravState::kNonTraversable)
      << "0.05 m from the ramp's side: a drop of 0.38 m beside it";
}

TEST(TruthDefinitionTest, ClearanceBlocksUnderATableButNotUnderAHighBeam) {
  const GroundTruth g =
      truthOf(sceneWith("  - table: {x: [-3, -2], y: [-1, 1], top: 0.40, thickness: 0.05}\n"
                        "  - box: {min: [-1, 2, 0.7], max: [1, 2.2, 0.8]}\n"));
  const TruthCell* under_table = cellAt(g, -2.55, 0.05, 0.0);
  EXPECT_TRUE(under_table->blocked) << "the table top is within the clearance height";
  EXPECT_EQ(under_table->tops_in_column, 2);
  const TruthCell* under_beam = cellAt(g, 0.05, 2.15, 0.0);
  EXPECT_FALSE(under_beam->blocked) << "the beam is above the clearance height";
  EXPECT_EQ(under_beam->state, TravState::kTraversable);
  EXPECT_EQ(cellAt(g, 0.05, 2.15, 0.8)->state, TravState::kNonTraversable) << "its top";
  EXPECT_EQ(cellAt(g, 0.05, 2.15, 0.8)->kind, SurfaceKind::kOther);
}

TEST(TruthDefinitionTest, FloorNextToAHazardIsScoredAsSuch) {
  const GroundTruth g = truthOf(sceneWith("  - box: {min: [1, -6, 0], max: [1.2, 6, 2]}\n"));
  EXPECT_EQ(cellAt(g, 0.85, 0.05, 0.0)->state, TravState::kNonTraversable);
  EXPECT_EQ(cellAt(g, 0.85, 0.05, 0.0)->kind, SurfaceKind::kNearHazard);
  EXPECT_EQ(cellAt(g, 0.45, 0.05, 0.0)->state, TravState::kTraversable);
  EXPECT_EQ(cellAt(g, 0.45, 0.05, 0.0)->kind, SurfaceKind::kNearHazard)
      << "within the footprint radius of a hazard cell";
  EXPECT_EQ(cellAt(g, -0.45, 0.05, 0.0)->kind, SurfaceKind::kFloor);
}

TEST(TruthDefinitionTest, TheTruthIsTheSameAtTheRobotsResolutionWhereTheGeometryIsExact) {
  // Lines of the geometry on both grids: a wall at x = 1 blocks the cells within 0.35 m of it.
  const Scene s = sceneWith("  - box: {min: [1, -6, 0], max: [1.2, 6, 2]}\n");
  const GroundTruth fine = truthOf(s, 0.05);
  EXPECT_EQ(cellAt(fine, 0.675, 0.025, 0.0)->state, TravState::kNonTraversable);
  EXPECT_EQ(cellAt(fine, 0.575, 0.025, 0.0)->state, TravState::kTraversable);
}
