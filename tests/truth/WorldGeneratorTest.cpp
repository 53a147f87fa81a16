#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "octree_trav/RobotParams.h"
#include "scenarios/GroundTruth.h"
#include "scenarios/RobotPoser.h"
#include "scenarios/SceneLoader.h"
#include "scenarios/WorldGenerator.h"

using namespace octotrav::scenarios;
using octotrav::RobotParams;
using octotrav::TravState;

namespace {
constexpr uint32_t kSeeds = 50;

Scene sceneOf(uint32_t seed, bool coarse) {
  const auto files = generateWorld(seed);
  auto s = parseScene(files[coarse ? 1 : 0].yaml, files[coarse ? 1 : 0].file_name);
  EXPECT_TRUE(s.isOk()) << s.status().message();
  return std::move(*s);
}

double num(const YAML::Node& n) { return n.as<double>(); }
}  // namespace

TEST(WorldGeneratorTest, TheSameSeedWritesTheSameBytes) {
  const auto a = generateWorld(7), b = generateWorld(7), c = generateWorld(8);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].file_name, "world_7.yaml");
  EXPECT_EQ(a[1].file_name, "world_7_res010.yaml");
  EXPECT_EQ(a[0].yaml, b[0].yaml);
  EXPECT_EQ(a[1].yaml, b[1].yaml);
  EXPECT_NE(a[0].yaml, c[0].yaml);
}

TEST(WorldGeneratorTest, BothFilesAreOneWorldAtTwoResolutions) {
  const Scene fine = sceneOf(3, false), coarse = sceneOf(3, true);
  EXPECT_EQ(fine.kind, SceneKind::kGenerated);
  EXPECT_EQ(fine.resolution_m, 0.0) << "the robot config's resolution";
  EXPECT_EQ(fine.max_range_m, 0.0) << "the robot config's range";
  EXPECT_DOUBLE_EQ(coarse.resolution_m, 0.1);
  EXPECT_EQ(fine.solids->solidCount(), coarse.solids->solidCount());
  EXPECT_DOUBLE_EQ(fine.path.length(), coarse.path.length());
  ASSERT_EQ(fine.levels.size(), 2u);
}

// Every part drawn lies in its range (the issue's): decks at 2-4 m, a concrete deck 0.05-0.5 m
// and a steel one 0.03-0.08 m thick, holes 0.2-1.5 m, ramps 5-25 deg, stairs of 0.12-0.2 by
// 0.25-0.35 m up to the deck and down into the pit, kerbs 0.05-0.3 m, tables and a beam with
// 0.2-0.8 m free under them, drops of 0.3-3 m.
TEST(WorldGeneratorTest, EveryPartIsDrawnWithinItsRange) {
  for (uint32_t seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const YAML::Node root = YAML::Load(generateWorld(seed)[0].yaml);
    int decks = 0, steel = 0, ramps = 0, flights_up = 0, flights_down = 0, kerbs = 0, tables = 0;
    int deck_holes = 0, floor_holes = 0, drops = 0, rubble = 0, beams = 0;
    std::vector<double> beam_bottoms;  // a beam's posts reach up to its bottom
    for (const auto& item : root["solids"]) {
      const YAML::Node n = item.begin()->second;
      if (item.begin()->first.Scalar() == "box" && num(n["min"][2]) > 0) {
        beam_bottoms.push_back(num(n["min"][2]));
      }
    }
    auto is_post = [&](const YAML::Node& n) {
      return std::any_of(beam_bottoms.begin(), beam_bottoms.end(),
                         [&](double b) { return std::abs(num(n["max"][2]) - b) < 1e-9; });
    };
    for (const auto& item : root["solids"]) {
      const std::string type = item.begin()->first.Scalar();
      const YAML::Node n = item.begin()->second;
      if (type == "slab" && n["surface"].Scalar() == "deck") {
        ++decks;
        EXPECT_GE(num(n["top"]), 2.0 - 0.02);
        EXPECT_LE(num(n["top"]), 4.0 + 0.02);
        // The concrete deck first, then the steel one.
        const double t = num(n["thickness"]);
        const bool in_range = decks == 1 ? t >= 0.05 && t <= 0.5 : t >= 0.03 && t <= 0.08;
        EXPECT_TRUE(in_range) << "deck " << decks << ": " << t << " m thick";
        steel += decks == 2;
        for (const auto& h : n["holes"]) {
          ++deck_holes;
          for (const char* k : {"x", "y"}) {
            const double w = num(h[k][1]) - num(h[k][0]);
            EXPECT_TRUE(w >= 0.2 && w <= 1.5) << w;
          }
        }
      } else if (type == "slab" && num(n["top"]) < 0) {
        ++drops;
        EXPECT_GE(-num(n["top"]), 0.3);
        EXPECT_LE(-num(n["top"]), 3.0);
      } else if (type == "slab") {
        for (const auto& h : n["holes"]) {
          ++floor_holes;
          (void)h;
        }
      } else if (type == "ramp") {
        ++ramps;
        EXPECT_GE(num(n["angle_deg"]), 5.0);
        EXPECT_LE(num(n["angle_deg"]), 25.0);
      } else if (type == "stairs") {
        EXPECT_GE(num(n["rise"]), 0.12);
        EXPECT_LE(num(n["rise"]), 0.2);
        EXPECT_GE(num(n["run"]), 0.25);
        EXPECT_LE(num(n["run"]), 0.35);
        ++(num(n["foot"][2]) < 0 ? flights_down : flights_up);
      } else if (type == "table") {
        ++tables;
        const double free = num(n["top"]) - num(n["thickness"]);
        EXPECT_TRUE(free >= 0.2 && free <= 0.8) << free;
      } else if (type == "box" && num(n["min"][2]) > 0) {
        ++beams;
        EXPECT_TRUE(num(n["min"][2]) >= 0.2 && num(n["min"][2]) <= 0.8);
      } else if (type == "box" && num(n["max"][2]) <= 0.3 && !is_post(n)) {
        ++kerbs;
        EXPECT_GE(num(n["max"][2]), 0.05);
      } else if (type == "rubble") {
        ++rubble;
      }
    }
    EXPECT_EQ(decks, 2);
    EXPECT_EQ(steel, 1) << "one steel deck";
    EXPECT_EQ(deck_holes, 2);
    EXPECT_EQ(ramps, 3) << "up to the decks, down from them, onto the platform";
    EXPECT_EQ(flights_up, 1);
    EXPECT_EQ(flights_down, 1) << "into the pit";
    EXPECT_GE(floor_holes, 2) << "the pit and at least one hole";
    EXPECT_EQ(drops, floor_holes) << "every hole in the floor has a bottom";
    EXPECT_GE(kerbs, 1);
    EXPECT_GE(tables, 1);
    EXPECT_GE(beams, 1);
    EXPECT_EQ(rubble, 1);
  }
}

// The robot drives on the floor and on the decks, and every place it drives over is traversable
// by the truth; every world has at least 300 hazard cells within the score band.
TEST(WorldGeneratorTest, ThePathIsDrivableOnBothLevelsAndTheWorldHasHazards) {
  RobotParams robot;
  for (uint32_t seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scene s = sceneOf(seed, true);
    const double deck = s.levels[1].height;
    bool on_floor = false, on_deck = false;
    for (const Waypoint& w : s.path.waypoints()) {
      on_floor = on_floor || w.z == 0.0;
      on_deck = on_deck || std::abs(w.z - deck) < 1e-9;
    }
    EXPECT_TRUE(on_floor && on_deck);
    const GroundTruth truth(s, robot, 0.1, [&](double x, double y) {
      return s.path.distanceTo(x, y) <= s.score_radius_m;
    });
    std::size_t hazards = 0;
    for (const TruthCell& c : truth.cells()) hazards += c.hazard() && !c.border && c.level >= 0;
    EXPECT_GE(hazards, 300u);
    const RobotPoser poser(*s.solids, s.path, Eigen::Isometry3d::Identity());
    int blocked = 0;
    for (double t = 0; t <= s.path.duration(); t += 0.025) {
      const PathSample p = s.path.at(t);
      const double z = poser.groundHeight(p.x, p.y, p.z_hint);
      const int ix = static_cast<int>(std::floor(p.x / 0.1)),
                iy = static_cast<int>(std::floor(p.y / 0.1));
      const int k = truth.columnIndex(ix, iy);
      ASSERT_GE(k, 0);
      const TruthCell* cell = nullptr;
      for (std::size_t q = truth.firstCell(k); q < truth.firstCell(k) + truth.cellCount(k); ++q) {
        if (std::abs(truth.cells()[q].z - z) < 0.1) cell = &truth.cells()[q];
      }
      ASSERT_NE(cell, nullptr) << "no ground under the path at " << p.x << ", " << p.y;
      if (cell->state != TravState::kTraversable && ++blocked <= 3) {
        ADD_FAILURE() << "the path crosses a hazard at " << p.x << ", " << p.y << ", " << z
                      << " (t " << cell->t << ", drop " << cell->drop << ", blocked "
                      << cell->blocked << ")";
      }
    }
    EXPECT_EQ(blocked, 0);
  }
}
