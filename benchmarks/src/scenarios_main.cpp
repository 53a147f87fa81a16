// octotrav_bench_scenarios: the scenario suite (as ctest runs it: each scene's test_scans) with
// the fast insertion and with exact per-ray casting, scene by scene; prints a line per scene on
// stderr and one JSON object with the largest differences on stdout.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "octree_trav/robot/RobotConfig.h"
#include "scenarios/ScenarioRunner.h"
#include "scenarios/SceneFiles.h"
#include "scenarios/SceneLoader.h"

int main(int argc, char** argv) {
  std::string only = argc > 1 ? argv[1] : "";
  auto robot = octotrav::robot::loadRobotConfig(octotrav::robot::defaultRobotConfigPath());
  if (!robot) {
    std::cerr << "octotrav_bench_scenarios: " << robot.status().message() << "\n";
    return 2;
  }
  double max_df1 = 0, max_dunsafe = 0;
  std::string worst = "-";
  int scenes = 0;
  for (const std::string& file : octotrav::scenarios::listSceneFiles()) {
    auto scene = octotrav::scenarios::loadScene(file);
    if (!scene) {
      std::cerr << "octotrav_bench_scenarios: " << scene.status().message() << "\n";
      return 2;
    }
    if (!only.empty() && scene->name != only) continue;
    double f1[2], unsafe[2], secs[2];
    for (int mode = 0; mode < 2; ++mode) {
      octotrav::scenarios::RunOptions opt;
      opt.max_scans = scene->test_scans;
      opt.insertion = mode == 0 ? octotrav::InsertionMode::kFast : octotrav::InsertionMode::kExact;
      auto r = octotrav::scenarios::runScenario(*scene, *robot, opt);
      if (!r) {
        std::cerr << "octotrav_bench_scenarios: " << r.status().message() << "\n";
        return 2;
      }
      f1[mode] = 100.0 * r->scores.front().f1();
      unsafe[mode] = 100.0 * r->scores.front().unsafeRate();
      secs[mode] = r->seconds_insert;
    }
    const double df1 = std::abs(f1[0] - f1[1]), du = std::abs(unsafe[0] - unsafe[1]);
    std::fprintf(stderr,
                 "%-12s F1 fast %6.2f exact %6.2f  unsafe%% fast %5.2f exact %5.2f  insert s fast "
                 "%6.2f exact %6.2f\n",
                 scene->name.c_str(), f1[0], f1[1], unsafe[0], unsafe[1], secs[0], secs[1]);
    if (df1 > max_df1) {
      max_df1 = df1;
      worst = scene->name;
    }
    max_dunsafe = std::max(max_dunsafe, du);
    ++scenes;
  }
  std::printf(
      "{\"scenes\":%d,\"max_df1_pp\":%.4f,\"worst_f1_scene\":\"%s\",\"max_dunsafe_pp\":%.4f}\n",
      scenes, max_df1, worst.c_str(), max_dunsafe);
  return 0;
}
