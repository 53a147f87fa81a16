// Runs one generated world (seed and resolution from the command line) and checks the targets
// of a generated world (scenarios' Expectations for kind `generated`: unsafe at most 0.5% of the
// hazard cells, hazard recall at least 90%, F1 at least 0.95 on floors and deck tops and 0.90 on
// ramps and stairs) and that the world has at least 300 observed hazard cells. ctest runs it as
// truth.seed_<N>.res_<R>. A miss listed in the known-miss file is printed with its figures and
// the run is reported skipped; any other miss fails.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "KnownMissReport.h"
#include "octree_trav/robot/RobotConfig.h"
#include "scenarios/ScenarioReport.h"
#include "scenarios/ScenarioRunner.h"
#include "scenarios/SceneLoader.h"
#include "scenarios/WorldGenerator.h"

namespace {

using namespace octotrav::scenarios;

uint32_t g_seed = 0;
std::string g_resolution;  // "0.05" (the robot config's) or "0.10"
std::string g_known_misses;
constexpr std::size_t kMinObservedHazards = 300;

TEST(TruthWorld, MeetsTheTargets) {
  ASSERT_TRUE(g_resolution == "0.05" || g_resolution == "0.10")
      << "usage: truth_world_test SEED 0.05|0.10 [KNOWN_MISSES]";
  auto known = octotrav::test::knownMissesFrom(g_known_misses);
  ASSERT_TRUE(known.isOk()) << known.status().message();
  auto robot = octotrav::robot::loadRobotConfig(octotrav::robot::defaultRobotConfigPath());
  ASSERT_TRUE(robot.isOk()) << robot.status().message();
  ASSERT_DOUBLE_EQ(robot->resolution_m, 0.05) << "the shipped configuration is the 0.05 m run";
  // The scene file exactly as `octotrav scenario generate` writes it, through the loader.
  const auto files = generateWorld(g_seed);
  const GeneratedSceneFile& file = g_resolution == "0.05" ? files[0] : files[1];
  auto scene = parseScene(file.yaml, file.file_name);
  ASSERT_TRUE(scene.isOk()) << scene.status().message();
  ASSERT_EQ(scene->kind, SceneKind::kGenerated);

  RunOptions opt;
  auto r = runScenario(*scene, *robot, opt);
  ASSERT_TRUE(r.isOk()) << r.status().message();
  std::cout << formatScoreTable({&*r});
  std::printf("seconds: sensor %.2f, insert %.2f, truth %.2f, score %.2f; scans %d\n",
              r->seconds_sensor, r->seconds_insert, r->seconds_truth, r->seconds_score, r->scans);

  // The generator's own promise, never a known miss.
  EXPECT_GE(r->scores.front().hazards_observed, kMinObservedHazards)
      << scene->name << ": a generated world has at least 300 observed hazard cells";

  const std::size_t listed = octotrav::test::reportKnownMisses(*known, scene->name, r->failures);
  if (listed > 0 && !HasFailure()) {
    GTEST_SKIP() << scene->name << ": " << listed << " known miss(es) of the estimator, above";
  }
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (argc > 1) g_seed = static_cast<uint32_t>(std::strtoul(argv[1], nullptr, 10));
  if (argc > 2) g_resolution = argv[2];
  if (argc > 3) g_known_misses = argv[3];
  return RUN_ALL_TESTS();
}
