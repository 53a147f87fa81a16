// Runs one scene file (the first command-line argument) in its short test form (test_scans)
// and checks the scene's expectations. ctest runs it once per scene as scenario.<scene>, with
// the known-miss file (--known-misses FILE): a miss listed there is printed with its figures
// and the run is reported skipped; any other miss fails.
#include <gtest/gtest.h>

#include <cstdio>
#include <iostream>
#include <string>

#include "KnownMissReport.h"
#include "octree_trav/robot/RobotConfig.h"
#include "scenarios/ScenarioReport.h"
#include "scenarios/ScenarioRunner.h"
#include "scenarios/SceneLoader.h"

namespace {

std::string g_scene_file;
std::string g_report_dir;  // optional second argument: write the run's report there
std::string g_known_misses;

TEST(SceneRun, MeetsExpectations) {
  ASSERT_FALSE(g_scene_file.empty()) << "usage: scenario_scene_test SCENE.yaml";
  auto known = octotrav::test::knownMissesFrom(g_known_misses);
  ASSERT_TRUE(known.isOk()) << known.status().message();
  auto robot = octotrav::robot::loadRobotConfig(octotrav::robot::defaultRobotConfigPath());
  ASSERT_TRUE(robot.isOk()) << robot.status().message();
  auto scene = octotrav::scenarios::loadScene(g_scene_file);
  ASSERT_TRUE(scene.isOk()) << scene.status().message();
  octotrav::scenarios::RunOptions opt;
  opt.max_scans = scene->test_scans;
  auto r = octotrav::scenarios::runScenario(*scene, *robot, opt);
  ASSERT_TRUE(r.isOk()) << r.status().message();
  std::cout << octotrav::scenarios::formatScoreTable({&*r});
  std::printf("seconds: sensor %.2f, insert %.2f, truth %.2f, score %.2f; rays %zu, returns %zu\n",
              r->seconds_sensor, r->seconds_insert, r->seconds_truth, r->seconds_score, r->rays,
              r->returns);
  if (!g_report_dir.empty()) {
    const octotrav::Status st = octotrav::scenarios::writeReport(g_report_dir, *scene, *r);
    EXPECT_TRUE(st.isOk()) << st.message();
  }
  EXPECT_GT(r->scans, 0);
  EXPECT_GT(r->scores.front().cells, 0u);
  const std::size_t listed = octotrav::test::reportKnownMisses(*known, scene->name, r->failures);
  if (listed > 0 && !HasFailure()) {
    GTEST_SKIP() << scene->name << ": " << listed << " known miss(es) of the estimator, above";
  }
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--known-misses" && i + 1 < argc) {
      g_known_misses = argv[++i];
    } else if (g_scene_file.empty()) {
      g_scene_file = a;
    } else {
      g_report_dir = a;
    }
  }
  return RUN_ALL_TESTS();
}
