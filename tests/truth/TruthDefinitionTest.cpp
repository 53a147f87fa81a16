// The truth's definitions on small scenes: ground within the step limit, drops, faces, the
// plane, clearance, tops only, kinds of surface.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <utility>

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

namespace {
// The columns of a row, from ix0 on, at the ground height z: 'T' traversable, 'H' hazard, '.' no
// cell there (the column's centre has no ground at z).
std::string rowAt(const GroundTruth& g, int ix0, int count, int iy, double z) {
  std::string out;
  for (int ix = ix0; ix < ix0 + count; ++ix) {
    const int k = g.columnIndex(ix, iy);
    char ch = '.';
    for (std::size_t q = g.firstCell(k); q < g.firstCell(k) + g.cellCount(k); ++q) {
      if (std::abs(g.cells()[q].z - z) < 1e-5) ch = g.cells()[q].hazard() ? 'H' : 'T';
    }
    out += ch;
  }
  return out;
}

// The footprint columns without ground of every drop-only cell, as (ix, iy).
std::set<std::pair<int, int>> dropColumns(const GroundTruth& g) {
  std::set<std::pair<int, int>> out;
  for (std::size_t q = 0; q < g.cells().size(); ++q) {
    for (const int* k = g.dropColumnsBegin(q); k != g.dropColumnsEnd(q); ++k) {
      out.emplace(g.ix0() + *k % g.width(), g.iy0() + *k / g.width());
    }
  }
  return out;
}
}  // namespace

TEST(TruthDefinitionTest, AColumnIsADropOnlyWhereNoPartOfItsSquareHoldsGround) {
  // A platform 1 m high whose edge runs through column 20 (x 2.0..2.1) at its quarter, middle
  // and three-quarter. The map's voxel column 20 holds the platform's top in each case, so the
  // truth's drop starts at column 21 in each; read at the centres alone it started at 20 for
  // the quarter (centre 2.05 beyond the edge), and the hazard band moved with it.
  for (const double edge : {2.025, 2.05, 2.075}) {
    SCOPED_TRACE(testing::Message() << "edge at x " << edge);
    const GroundTruth g = truthOf(sceneWith("  - box: {min: [-6, -6, 0], max: [" +
                                            std::to_string(edge) + ", 6, 1], surface: floor}\n"));
    const auto drops = dropColumns(g);
    ASSERT_FALSE(drops.empty());
    EXPECT_EQ(drops.begin()->first, 21) << "column 20 holds the platform's top in part";
    // Columns 14-19 on the platform: the footprint (3 columns each way at 0.1 m) reaches
    // column 21 from column 18 on. Column 20's own cell is the centre's: on the platform
    // for the three-quarter placement (a hazard), on the floor below for the quarter.
    EXPECT_EQ(rowAt(g, 14, 6, 0, 1.0), "TTTTHH");
    const std::string col20 = rowAt(g, 20, 1, 0, 1.0);
    if (edge > 2.06) {
      EXPECT_EQ(col20, "H");
    } else if (edge < 2.04) {
      EXPECT_EQ(col20, ".");
    }
    if (col20 == "H") {
      const TruthCell* c = cellAt(g, 2.05, 0.05, 1.0);
      EXPECT_TRUE(c->drop_only);
    }
  }
}

TEST(TruthDefinitionTest, AHolesDropIsTheColumnsWhollyInsideIt) {
  // A hole from x0 to x0 + 1 m across rows -5..4 (y -0.5..0.5), its x edges at a quarter,
  // the middle or three-quarters of columns 0 and 10: the drop is columns 1-9 in each case
  // (centres alone gave 0-9 for the quarter, 1-10 for three-quarters), and so is the hazard
  // band: every cell whose footprint reaches column 1 or 9, columns -2..12 on the hole's rows.
  for (const double x0 : {0.025, 0.05, 0.075}) {
    SCOPED_TRACE(testing::Message() << "hole from x " << x0);
    const GroundTruth g = truthOf(sceneWith(
        "", "  - slab: {x: [-6, 6], y: [-6, 6], top: 0.0, thickness: 0.2, holes: [{x: [" +
                std::to_string(x0) + ", " + std::to_string(x0 + 1.0) + "], y: [-0.5, 0.5]}]}\n"));
    // Every drop column lies wholly inside the hole, and on each of its rows the first and the
    // last of them are reached by a footprint from beside the hole.
    const auto drops = dropColumns(g);
    for (const auto& [ix, iy] : drops) {
      EXPECT_TRUE(ix >= 1 && ix <= 9 && iy >= -5 && iy <= 4) << ix << ", " << iy;
    }
    for (int iy = -5; iy <= 4; ++iy) {
      EXPECT_EQ(drops.count({1, iy}), 1u) << iy;
      EXPECT_EQ(drops.count({9, iy}), 1u) << iy;
    }
    // Columns -4..14 on row 0: columns 0 and 10 have a cell only where their centre is on the
    // slab (x0 beyond 0.05 for column 0, x0 + 1 beyond 1.05 for column 10).
    const std::string row = rowAt(g, -4, 19, 0, 0.0);
    std::string want = "TTHH?.........?HHTT";
    want[4] = x0 > 0.06 ? 'H' : x0 < 0.04 ? '.' : row[4];
    want[14] = x0 > 0.06 ? '.' : x0 < 0.04 ? 'H' : row[14];
    EXPECT_EQ(row, want);
  }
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
  // A 5 cm kerb, a 20 deg ramp (0.36 m per metre, no face anywhere).
  const GroundTruth g =
      truthOf(sceneWith("  - box: {min: [-4, -4, 0], max: [-1, -3, 0.05]}\n"
                        "  - ramp: {foot: [1, -2, 0], length: 2, width: 2, angle_deg: 20}\n"));
  const TruthCell* kerb = cellAt(g, -2.55, -3.15, 0.0);
  EXPECT_FLOAT_EQ(kerb->step_m, 0.f) << "at 0.1 m a rise of 5 cm between columns is a slope";
  EXPECT_FLOAT_EQ(kerb->plane_share, kerb->support) << "no face: one piece of ground";
  EXPECT_EQ(kerb->state, TravState::kTraversable) << "t " << kerb->t;
  const GroundTruth fine =
      truthOf(sceneWith("  - box: {min: [-4, -4, 0], max: [-1, -3, 0.05]}\n"), 0.05);
  const TruthCell* kerb_fine = cellAt(fine, -2.525, -3.125, 0.0);
  EXPECT_NEAR(kerb_fine->step_m, 0.05, 1e-6) << "at 0.05 m it is a face";
  EXPECT_LT(kerb_fine->plane_share, kerb_fine->support) << "the face cuts the footprint";
  EXPECT_NEAR(kerb_fine->t, 0.4 * 0.05 / 0.2, 1e-5) << "the face alone: its level is flat";
  const TruthCell* ramp = cellAt(g, 2.05, -1.95, 1.05 * std::tan(20 * M_PI / 180));
  EXPECT_FLOAT_EQ(ramp->step_m, 0.f);
  EXPECT_FLOAT_EQ(ramp->plane_share, ramp->support) << "a ramp is one piece of ground";
  EXPECT_NEAR(ramp->slope_rad, 20 * M_PI / 180, 1e-4);
  EXPECT_NEAR(ramp->roughness_m, 0.0, 1e-4);
  EXPECT_NEAR(ramp->t, 0.4 * 20.0 / 30.0, 1e-3);
  EXPECT_EQ(ramp->kind, SurfaceKind::kRamp);
  EXPECT_EQ(cellAt(g, 2.05, -1.05, 1.05 * std::tan(20 * M_PI / 180))->state,
            TravState::kNonTraversable)
      << "0.05 m from the ramp's side: a drop of 0.38 m beside it";
}

TEST(TruthDefinitionTest, AStepUnderTheLimitIsTheStepTermsAloneOnEitherLevel) {
  // Steps along y = 3 on flat floor. The plane is fitted to the level the cell stands on, so
  // at and near the step t is the face's 0.4 h/h* and nothing else (a plane across the step
  // would lean: 21 deg and 4 cm of roughness at 15 cm).
  for (const double res : {0.1, 0.05}) {
    for (const double h : {0.10, 0.15}) {
      const std::string box =
          "  - box: {min: [-4, 3, 0], max: [4, 4, " + std::to_string(h) + "]}\n";
      const GroundTruth g = truthOf(sceneWith(box), res);
      int near_step = 0;
      for (double y = 2.5 + res / 2; y < 3.5; y += res) {
        const double z = y < 3 ? 0.0 : h;
        const TruthCell* c = cellAt(g, res / 2, y, z);
        ASSERT_NEAR(c->z, z, 1e-6);
        SCOPED_TRACE(testing::Message() << "res " << res << " h " << h << " y " << y);
        EXPECT_EQ(c->state, TravState::kTraversable) << "t " << c->t;
        EXPECT_FALSE(c->drop);
        EXPECT_NEAR(c->slope_rad, 0.0, 1e-6);
        EXPECT_NEAR(c->roughness_m, 0.0, 1e-6);
        if (c->step_m > 0) {
          ++near_step;
          EXPECT_NEAR(c->step_m, h, 1e-6);
          EXPECT_NEAR(c->t, 0.4 * h / 0.2, 1e-5);
          EXPECT_LT(c->plane_share, c->support) << "the face cuts the footprint";
        } else {
          EXPECT_NEAR(c->t, 0.0, 1e-6);
        }
      }
      // Every column whose footprint reaches over the step, on both sides: 0.35 m each.
      EXPECT_EQ(near_step, res == 0.1 ? 6 : 14) << "res " << res << " h " << h;
    }
  }
  // 25 cm is over the step limit: a rise from below (and blocked), a drop from above.
  const GroundTruth g = truthOf(sceneWith("  - box: {min: [-4, 3, 0], max: [4, 4, 0.25]}\n"));
  const TruthCell* below = cellAt(g, 0.05, 2.95, 0.0);
  EXPECT_EQ(below->state, TravState::kNonTraversable);
  EXPECT_TRUE(below->blocked);
  const TruthCell* above = cellAt(g, 0.05, 3.05, 0.25);
  EXPECT_EQ(above->state, TravState::kNonTraversable);
  EXPECT_TRUE(above->drop_only);
  EXPECT_EQ(cellAt(g, 0.05, 3.35, 0.25)->state, TravState::kTraversable) << "0.35 m on";
}

TEST(TruthDefinitionTest, ARampUnderTheSlopeLimitIsOnePieceOfGroundAtAnyHeading) {
  // A 28 deg ramp laid at 45 deg to the grid: the ground is joined across 4-neighbours only
  // (the pairs faces are measured on), which differ by 0.1 tan(28) cos(45) = 3.8 cm here, under
  // the 5.8 cm of a face: the ramp is one piece, its plane the ramp's.
  const GroundTruth g = truthOf(sceneWith(
      "  - ramp: {foot: [-1, -1, 0], length: 3, width: 3, angle_deg: 28, yaw_deg: 45}\n"));
  const double along = std::sqrt(2.0) * 1.05;  // the column centre (0.05, 0.05) up the ramp
  const TruthCell* c = cellAt(g, 0.05, 0.05, along * std::tan(28 * M_PI / 180));
  EXPECT_FALSE(c->drop);
  EXPECT_FLOAT_EQ(c->step_m, 0.f);
  EXPECT_FLOAT_EQ(c->plane_share, c->support);
  EXPECT_NEAR(c->slope_rad, 28 * M_PI / 180, 1e-4);
  EXPECT_EQ(c->state, TravState::kTraversable) << "t " << c->t;
}

TEST(TruthDefinitionTest, StairTreadsArePiecesOfGroundAndRisersFaces) {
  // Flights of 12 steps up +x from x = -2, a landing at the top. Each tread is the ground of
  // the cells on it (flat: no slope, no roughness), each riser a face. A tread cell is
  // traversable, t = 0.4 rise/h*, where its footprint reaches no farther than the risers next
  // to its tread; where it reaches a second riser, two risers (over h*) up are a rise within
  // the clearance (blocked) and two down a drop. Share of traversable tread cells, by grid and
  // tread (the same for every rise under h*): a footprint 0.7 m across spans 2-3 treads.
  struct Share {
    double res, run;
    int traversable, cells;
  };
  for (const Share& e :
       {Share{0.1, 0.25, 9, 12}, Share{0.1, 0.30, 18, 18}, Share{0.1, 0.35, 18, 18},
        Share{0.05, 0.25, 6, 30}, Share{0.05, 0.30, 24, 36}, Share{0.05, 0.35, 42, 42}}) {
    for (const double rise : {0.12, 0.15, 0.18, 0.20}) {
      const int n = 12;
      const std::string flight =
          "  - stairs: {foot: [-2, 0, 0], steps: 12, rise: " + std::to_string(rise) +
          ", run: " + std::to_string(e.run) + ", width: 1.2}\n  - box: {min: [" +
          std::to_string(-2 + n * e.run) + ", -0.6, 0], max: [" +
          std::to_string(-2 + n * e.run + 1.5) + ", 0.6, " + std::to_string(n * rise) + "]}\n";
      // The centre line only: a truth over the whole scene at 0.05 m costs a fifth of a second.
      const GroundTruth g(sceneWith(flight), RobotParams{}, e.res,
                          [](double x, double y) { return std::abs(y) < 0.2 && x > -2 && x < 2; });
      SCOPED_TRACE(testing::Message() << "res " << e.res << " rise " << rise << " run " << e.run);
      int traversable = 0, cells = 0;
      // Treads 3 to 8 on the flight's centre line, away from its foot and top: the columns
      // whose centres lie on the tread (one on a riser's line could be either).
      for (int i = 3; i < n - 3; ++i) {
        const double z = rise * (i + 1), x0 = -2 + i * e.run, x1 = x0 + e.run;
        for (int k = static_cast<int>(std::floor(x0 / e.res)); (k + 0.5) * e.res < x1; ++k) {
          const double x = (k + 0.5) * e.res;
          if (x < x0 + 1e-6 || x > x1 - 1e-6) continue;
          const TruthCell* c = cellAt(g, x, e.res / 2, z);
          ASSERT_NEAR(c->z, z, 1e-5) << "x " << x;
          ++cells;
          EXPECT_TRUE(c->kind == SurfaceKind::kStairs || c->kind == SurfaceKind::kNearHazard);
          if (c->state == TravState::kTraversable) {
            ++traversable;
            EXPECT_NEAR(c->step_m, rise, 1e-5);
            EXPECT_NEAR(c->t, 0.4 * rise / 0.2, 1e-4);
            EXPECT_NEAR(c->slope_rad, 0.0, 1e-6) << "the tread alone: flat";
            EXPECT_NEAR(c->roughness_m, 0.0, 1e-6);
            EXPECT_LT(c->plane_share, c->support) << "the risers cut the footprint";
          } else {
            EXPECT_TRUE(c->blocked || c->drop || c->step_m >= 0.2f - 1e-5f) << "t " << c->t;
          }
        }
      }
      EXPECT_EQ(cells, e.cells);
      // A riser of h* reaches the step limit: every tread is a hazard.
      EXPECT_EQ(traversable, rise < 0.2 ? e.traversable : 0);
    }
  }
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
