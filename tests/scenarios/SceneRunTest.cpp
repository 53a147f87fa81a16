// Runs one scene file (the first command-line argument) in its short test form (test_scans)
// and checks the scene's expectations. ctest runs it once per scene as scenario.<scene>.
#include <gtest/gtest.h>

#include <cstdio>
#include <iostream>
#include <string>

#include "octree_trav/robot/RobotConfig.h"
#include "scenarios/ScenarioReport.h"
#include "scenarios/ScenarioRunner.h"
#include "scenarios/SceneLoader.h"

namespace {

std::string g_scene_file;
std::string g_report_dir;  // optional second argument: write the run's report there

TEST(SceneRun, MeetsExpectations) {
  ASSERT_FALSE(g_scene_file.empty()) << "usage: scenario_scene_test SCENE.yaml";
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
  for (const std::string& f : r->failures) ADD_FAILURE() << scene->name << ": " << f;
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (argc > 1) g_scene_file = argv[1];
  if (argc > 2) g_report_dir = argv[2];
  return RUN_ALL_TESTS();
}
