#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "scenarios/ScenarioCommand.h"

namespace fs = std::filesystem;

namespace {
int run(std::vector<std::string> args) {
  args.insert(args.begin(), "scenario");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return octotrav::scenarios::scenarioCommandMain(static_cast<int>(argv.size()), argv.data());
}

std::string writeFile(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(testing::TempDir()) / "scenario_command_test";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(ScenarioCommandTest, UsageErrorsExitTwo) {
  EXPECT_EQ(run({"--help"}), 0);
  EXPECT_EQ(run({"run", "--help"}), 0);
  EXPECT_EQ(run({}), 2);
  EXPECT_EQ(run({"fly"}), 2);
  EXPECT_EQ(run({"run"}), 2);
  EXPECT_EQ(run({"run", "--bogus"}), 2);
  EXPECT_EQ(run({"run", "flat_floor", "--all"}), 2);
  EXPECT_EQ(run({"run", "--max-scans", "zero", "flat_floor"}), 2);
  EXPECT_EQ(run({"run", "no/such/scene.yaml"}), 2);
  const std::string loose = writeFile(
      "loose.yaml",
      "kind: traversable\nexpect: {coverage_min: 0.1}\npath: [{x: 0, y: 0}, {x: 1, y: 0}]\n"
      "solids: [{box: {min: [0,0,0], max: [1,1,1]}}]\n");
  EXPECT_EQ(run({"run", loose}), 2);
}

TEST(ScenarioCommandTest, RunWritesTheReportAndExitsByTheVerdict) {
  const std::string scene =
      writeFile("tiny.yaml",
                "kind: rough\nresolution_m: 0.2\nmax_range_m: 6\nscore_radius_m: 1.5\n"
                "path: [{x: 0, y: 0, z: 0, speed: 1.0}, {x: 0.3, y: 0, z: 0}]\n"
                "solids: [{slab: {x: [-6, 6], y: [-6, 6], top: 0.0, thickness: 0.2}}]\n");
  const fs::path dir = fs::path(testing::TempDir()) / "scenario_command_report";
  fs::remove_all(dir);
  const int rc = run({"run", scene, "--report", dir.string(), "--quiet"});
  ASSERT_TRUE(rc == 0 || rc == 1) << rc;
  for (const char* f : {"tiny.ot", "tiny_ground_map.png", "tiny_ground_truth.png",
                        "tiny_ground_errors.png", "tiny_scores.json"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / f)) << f;
  }
  const std::string json = readFile(dir / "tiny_scores.json");
  EXPECT_NE(json.find("\"scenario\": \"tiny\""), std::string::npos);
  EXPECT_NE(json.find("\"scans\": 4"), std::string::npos) << json;
  EXPECT_NE(json.find(rc == 0 ? "\"passed\": true" : "\"passed\": false"), std::string::npos);
}
