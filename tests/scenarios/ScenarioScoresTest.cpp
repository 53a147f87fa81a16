#include <gtest/gtest.h>

#include <cmath>

#include "octree_trav/TraversabilityMap.h"
#include "scenarios/ScenarioRunner.h"
#include "scenarios/ScenarioScores.h"
#include "scenarios/SceneLoader.h"

using namespace octotrav::scenarios;

TEST(ScenarioScoresTest, RatesFromCounts) {
  ScoreSet s;
  s.cells = 1000;
  s.observed = 900;
  s.truth_traversable = 800;
  s.true_pos = 720;
  s.false_neg = 80;
  s.hazards = 200;
  s.false_pos = 4;  // one of them on a cell no ray saw
  s.observed_false_pos = 3;
  s.map_unknown = 45;
  s.hazards_observed = 100;
  s.hazards_found = 90;
  s.map_non_traversable = 95;
  EXPECT_NEAR(s.precision(), 720.0 / 723.0, 1e-12);
  EXPECT_NEAR(s.recall(), 0.9, 1e-12);
  EXPECT_NEAR(s.f1(), 2 * s.precision() * 0.9 / (s.precision() + 0.9), 1e-12);
  EXPECT_NEAR(s.hazardRecall(), 0.9, 1e-12);
  const double hp = 90.0 / 95.0;
  EXPECT_NEAR(s.hazardF1(), 2 * hp * 0.9 / (hp + 0.9), 1e-12);
  EXPECT_NEAR(s.unsafeRate(), 0.004, 1e-12);
  EXPECT_NEAR(s.unsafeShareOfHazards(), 0.02, 1e-12);
  EXPECT_NEAR(s.unknownShare(), 0.05, 1e-12);
  EXPECT_NEAR(s.coverage(), 0.95, 1e-12);
  s.overlap_answers = 200;
  s.mixups = 2;
  EXPECT_NEAR(s.mixupRate(), 0.01, 1e-12);
  EXPECT_DOUBLE_EQ(kindF1(s, SurfaceKind::kFloor), s.f1());
  EXPECT_DOUBLE_EQ(kindF1(s, SurfaceKind::kStairs), s.f1()) << "treads are mixed, as ramps";
  EXPECT_DOUBLE_EQ(kindF1(s, SurfaceKind::kOther), s.hazardF1()) << "obstacle tops: hazards";
  EXPECT_NE(s.f1(), s.hazardF1());
}

TEST(ScenarioScoresTest, AKindWithNoTraversableCellHasF1OneUnlessTheMapClaimsOne) {
  // A flight with risers of h*: every tread a hazard. Answered non_traversable or unknown
  // throughout, nothing was missed and nothing claimed wrongly: F1 1 (the hazards answered
  // unknown count against hazard recall, not here).
  ScoreSet s;
  s.cells = s.observed = s.hazards = s.hazards_observed = 50;
  s.map_non_traversable = s.hazards_found = 40;
  s.map_unknown = s.hazards_unknown = 10;
  EXPECT_DOUBLE_EQ(s.f1(), 1.0);
  EXPECT_DOUBLE_EQ(kindF1(s, SurfaceKind::kStairs), 1.0);
  // One tread answered traversable: every traversable claim is wrong, F1 0.
  s.false_pos = s.observed_false_pos = 1;
  s.map_unknown = s.hazards_unknown = 9;
  EXPECT_DOUBLE_EQ(s.precision(), 0.0);
  EXPECT_DOUBLE_EQ(s.f1(), 0.0);
  EXPECT_DOUBLE_EQ(kindF1(s, SurfaceKind::kStairs), 0.0);
  // A kind with traversable cells and no traversable answer: recall 0, F1 0.
  ScoreSet t;
  t.cells = t.observed = t.truth_traversable = t.false_neg = t.map_unknown = 20;
  EXPECT_DOUBLE_EQ(t.f1(), 0.0);
}

TEST(ScenarioScoresTest, ExpectationsNameWhatWasMissed) {
  auto scene = parseScene(
      "kind: multi_level\npath: [{x: 0, y: 0}, {x: 1, y: 0}]\n"
      "levels: [{name: floor, z_max: 1.5}, {name: deck, z_min: 1.5}]\n"
      "solids: [{box: {min: [0,0,0], max: [1,1,1]}}]\n",
      "m.yaml");
  ASSERT_TRUE(scene.isOk()) << scene.status().message();
  std::vector<ScoreSet> s(3);
  s[0].cells = s[1].cells = 100;
  s[0].truth_traversable = s[1].truth_traversable = 100;
  s[0].true_pos = s[1].true_pos = 100;
  s[0].overlap_answers = 100;
  s[0].mixups = 1;  // 1% > 0.5%
  s[1].name = "floor";
  s[2].name = "deck";  // no cells: a level never scored is a miss
  const auto miss = checkExpectations(*scene, s);
  ASSERT_EQ(miss.size(), 2u);
  EXPECT_NE(miss[0].find("mix-up"), std::string::npos);
  EXPECT_NE(miss[1].find("deck"), std::string::npos);
}

TEST(ScenarioScoresTest, AnEmptyMapAnswersNothingAndIsNeverUnsafe) {
  auto scene = parseScene(
      "kind: rough\npath: [{x: 0, y: 0, z: 0}, {x: 1, y: 0, z: 0}]\n"
      "solids: [{slab: {x: [-3, 3], y: [-3, 3], top: 0.0, thickness: 0.2}},\n"
      "         {box: {min: [1, -3, 0], max: [3, 3, 0.3]}}]\n",
      "e.yaml");
  ASSERT_TRUE(scene.isOk()) << scene.status().message();
  octotrav::RobotParams params;
  params.resolution_m = 0.1;
  const octotrav::TraversabilityMap map(params);
  GroundTruth truth(*scene, params, 0.1,
                    [](double x, double y) { return std::abs(x) < 2 && std::abs(y) < 2; });
  // Before any ray: every cell is scored, none observed, none unsafe.
  ScoreSet all = scoreMap(map, truth, *scene).levels.at(0);
  EXPECT_EQ(all.cells + all.border, truth.cells().size());
  EXPECT_EQ(all.observed, 0u);
  EXPECT_GT(all.border, 0u) << "the step's edge is a truth border";
  // Every cell seen: the empty map answers each unknown.
  for (std::size_t q = 0; q < truth.cells().size(); ++q) {
    truth.markGroundSeen(q);
    truth.markDropSeen(q);
  }
  const ScoreSets sets = scoreMap(map, truth, *scene);
  ASSERT_EQ(sets.levels.size(), 2u);
  all = sets.levels[0];
  EXPECT_EQ(all.observed, all.cells);
  EXPECT_EQ(all.map_unknown, all.cells);
  EXPECT_EQ(all.false_pos, 0u);
  EXPECT_DOUBLE_EQ(all.coverage(), 0.0);
  EXPECT_DOUBLE_EQ(all.recall(), 0.0);
  EXPECT_DOUBLE_EQ(all.hazardRecall(), 0.0) << "a hazard answered unknown is not found";
  EXPECT_EQ(all.hazards_unknown, all.hazards);
  EXPECT_GT(all.truth_traversable, 0u);
  EXPECT_LT(all.truth_traversable, all.cells);
  const ScoreSet& near = sets.kinds[static_cast<int>(SurfaceKind::kNearHazard)];
  EXPECT_GT(near.cells, 0u) << "the floor before the step";
  EXPECT_EQ(sets.kinds[static_cast<int>(SurfaceKind::kOther)].cells +
                sets.kinds[static_cast<int>(SurfaceKind::kFloor)].cells + near.cells,
            all.cells);
}
