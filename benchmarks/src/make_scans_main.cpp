// octotrav_bench_make_scans: records a scenario scene's simulated scans into a scan file, the
// shared input of a side-by-side comparison.
#include <iostream>
#include <string>
#include <vector>

#include "ScanFile.h"
#include "SimulatedScans.h"
#include "octree_trav/robot/RobotConfig.h"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  std::string scene, out;
  int max_scans = 0;
  double speed = 0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    try {
      if (args[i] == "--max-scans" && i + 1 < args.size()) {
        max_scans = std::stoi(args[++i]);
      } else if (args[i] == "--speed" && i + 1 < args.size()) {
        speed = std::stod(args[++i]);
      } else if (args[i] == "--out" && i + 1 < args.size()) {
        out = args[++i];
      } else if (scene.empty() && !args[i].empty() && args[i][0] != '-') {
        scene = args[i];
      } else {
        scene.clear();
        break;
      }
    } catch (const std::exception&) {
      scene.clear();
      break;
    }
  }
  if (scene.empty() || out.empty()) {
    std::cerr << "usage: octotrav_bench_make_scans SCENE --out FILE [--max-scans N] [--speed V]\n";
    return 2;
  }
  auto robot = octotrav::robot::loadRobotConfig(octotrav::robot::defaultRobotConfigPath());
  if (!robot) {
    std::cerr << "octotrav_bench_make_scans: " << robot.status().message() << "\n";
    return 2;
  }
  auto sim = octotrav::bench::SimulatedScans::open(scene, *robot, {max_scans, speed});
  if (!sim) {
    std::cerr << "octotrav_bench_make_scans: " << sim.status().message() << "\n";
    return 2;
  }
  std::vector<octotrav::bench::RecordedScan> scans;
  octotrav::bench::RecordedScan s;
  std::size_t points = 0;
  while ((*sim)->next(s)) {
    points += s.points_sensor.size();
    scans.push_back(std::move(s));
  }
  if (auto st = octotrav::bench::writeScanFile(out, scans); !st) {
    std::cerr << "octotrav_bench_make_scans: " << st.message() << "\n";
    return 2;
  }
  std::cout << scans.size() << " scans, " << points << " points -> " << out << "\n";
  return 0;
}
