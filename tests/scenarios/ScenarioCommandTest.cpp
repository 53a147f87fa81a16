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

TEST(ScenarioCommandTest, GenerateWritesOneWorldsSceneFiles) {
  const fs::path dir = fs::path(testing::TempDir()) / "scenario_generate" / "new";
  fs::remove_all(dir.parent_path());
  ASSERT_EQ(run({"generate", "--seed", "12", "--out", dir.string()}), 0);
  const std::string fine = readFile(dir / "world_12.yaml");
  EXPECT_NE(fine.find("kind: generated"), std::string::npos);
  EXPECT_EQ(fine.find("resolution_m"), std::string::npos) << "the robot config's resolution";
  EXPECT_NE(readFile(dir / "world_12_res010.yaml").find("resolution_m: 0.1"), std::string::npos);
  ASSERT_EQ(run({"generate", "--seed", "12", "--out", dir.string()}), 0);
  EXPECT_EQ(readFile(dir / "world_12.yaml"), fine) << "the same seed writes the same bytes";
  EXPECT_EQ(run({"generate", "--out", dir.string(), "--seed", "4294967295"}), 0);

  EXPECT_EQ(run({"generate", "--help"}), 0);
  EXPECT_EQ(run({"generate", "--out", dir.string()}), 2) << "no seed";
  EXPECT_EQ(run({"generate", "--seed", "12"}), 2) << "no folder";
  for (const char* bad : {"-1", "1.5", "abc", "", "4294967296", "+3"}) {
    EXPECT_EQ(run({"generate", "--seed", bad, "--out", dir.string()}), 2) << bad;
  }
  const std::string file = writeFile("not_a_folder", "x");
  EXPECT_EQ(run({"generate", "--seed", "1", "--out", file}), 2);
  EXPECT_EQ(run({"generate", "--seed", "1", "--out", file + "/below"}), 2);
}

TEST(ScenarioCommandTest, RunPrintsTheScoresAsJson) {
  const fs::path dir = fs::path(testing::TempDir()) / "scenario_generate_json";
  fs::remove_all(dir);
  ASSERT_EQ(run({"generate", "--seed", "5", "--out", dir.string()}), 0);
  testing::internal::CaptureStdout();
  const int rc =
      run({"run", (dir / "world_5_res010.yaml").string(), "--max-scans", "3", "--quiet", "--json"});
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_TRUE(rc == 0 || rc == 1) << rc;
  EXPECT_EQ(out.rfind("[\n{", 0), 0u) << out.substr(0, 200);
  for (const char* key : {"\"kinds\"", "\"name\": \"ramp\"", "\"hazard_recall\"",
                          "\"unsafe_share_of_hazards\"", "\"kind_f1\"", "\"failures\""}) {
    EXPECT_NE(out.find(key), std::string::npos) << key;
  }
}
