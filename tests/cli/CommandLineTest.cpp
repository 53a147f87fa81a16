// The command line itself: both ways of giving a value, --version, negative numbers as
// coordinates, and bad usage ending with exit 2 and a message naming the problem.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "CliTestSupport.h"

namespace octotrav::cli_test {
namespace {

class CommandLine : public SceneMapTest {};

TEST(CommandLineVersion, PrintsTheProjectVersionOnOneLine) {
  const RunResult r = runOctotrav({"--version"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, std::string(OCTOTRAV_PROJECT_VERSION) + "\n");
  EXPECT_EQ(r.err, "");
}

TEST(CommandLineHelp, HelpAllListsEveryOptionOfEveryCommand) {
  const RunResult r = runOctotrav({"--help-all"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* opt :
       {"--robot CONFIG", "--resolution M", "--max-range M", "--voxel M", "--pose", "--skip-bad",
        "--baseline-octomap", "--out MAP.ot", "--json", "--png FILE", "--height Z",
        "--cell-pixels N", "--ply FILE", "--color-ot FILE", "--version", "scenario", "tactile"}) {
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt << " in\n" << r.out;
  }
}

TEST_F(CommandLine, ValuesAfterAnEqualsSignAsAfterASpace) {
  const std::string pcd = dir_.file("scene.pcd");  // written by buildSceneMap
  const RunResult built =
      runOctotrav({"build", "--resolution=0.1", std::string("--pose=") + kScenePose,
                   "--out=" + dir_.file("eq.ot"), pcd});
  ASSERT_EQ(built.exit_code, 0) << built.err;
  EXPECT_EQ(keyValue(built.err, "resolution_m"), "0.1");
  const RunResult spaced = runOctotrav({"query", map_, "0.5", "0.5", "0"});
  const RunResult equals = runOctotrav({"query", "--robot=" + std::string(OCTOTRAV_ROBOT_CONFIG),
                                        dir_.file("eq.ot"), "0.5", "0.5", "0"});
  ASSERT_EQ(equals.exit_code, 0) << equals.err;
  EXPECT_EQ(equals.out, spaced.out);
  const RunResult png =
      runOctotrav({"export", map_, "--png=" + dir_.file("a.png"), "--height=-0.0"});
  EXPECT_EQ(png.exit_code, 0) << png.err;
  EXPECT_TRUE(fileExists(dir_.file("a.png")));
}

TEST_F(CommandLine, NegativeNumbersAreCoordinates) {
  const RunResult r = runOctotrav({"query", map_, "-1", "-2", "0", "-.5", "-0.5", "-1e-3"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> answer = lines(r.out);
  ASSERT_EQ(answer.size(), 2u) << r.out;
  // The answering voxel's centre is within a voxel (0.1 m) of the point asked.
  EXPECT_NEAR(std::stod(answer[0]), -1.0, 0.1) << answer[0];
  EXPECT_NEAR(std::stod(answer[1]), -0.5, 0.1) << answer[1];
  const RunResult json = runOctotrav({"query", "--json", map_, "-1", "-2", "0"});
  ASSERT_EQ(json.exit_code, 0) << json.err;
  EXPECT_EQ(json.out.rfind("{\"x\":", 0), 0u) << json.out;
  // After MAP.ot everything is a coordinate, an option name too.
  const RunResult late = runOctotrav({"query", map_, "0", "0", "--json"});
  EXPECT_EQ(late.exit_code, 2);
  EXPECT_NE(late.err.find("coordinate 3 '--json'"), std::string::npos) << late.err;
  // A negative value of an option is the option's value.
  const RunResult png =
      runOctotrav({"export", map_, "--png", dir_.file("b.png"), "--height", "-1"});
  EXPECT_EQ(png.exit_code, 0) << png.err;
}

TEST_F(CommandLine, BadUsageIsExitTwoWithTheProblemNamed) {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"info", "--bogus", map_}, "octotrav info: unknown option '--bogus'"},
      {{"info", "--bogus=3", map_}, "unknown option '--bogus=3'"},
      {{"info", map_, map_}, "octotrav info: unexpected argument '" + map_ + "'"},
      {{"info"}, "octotrav info: MAP.ot is required"},
      {{"info", "--robot"}, "octotrav info: --robot needs a value"},
      {{"build", "--out"}, "octotrav build: --out needs a value"},
      {{"build", map_}, "octotrav build: --out is required"},
      {{"build", "--out", dir_.file("x.ot")}, "octotrav build: INPUT is required"},
      {{"export", map_, "--height"}, "octotrav export: --height needs a value"},
      {{"query", "--frobnicate", map_, "0", "0", "0"}, "octotrav query: unknown option"},
      {{"query", "--json=maybe", map_, "0", "0", "0"},
       "octotrav query: Could not convert: --json = maybe"},
      {{"frobnicate"}, "octotrav frobnicate: unknown command"},
      {{"--frobnicate"}, "unknown option '--frobnicate'"},
  };
  for (const Case& c : cases) {
    const RunResult r = runOctotrav(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.message << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "") << c.message;
  }
  EXPECT_FALSE(fileExists(dir_.file("x.ot")));
}

TEST_F(CommandLine, HelpOfEveryCommandStartsWithItsUsage) {
  for (const char* cmd : {"build", "info", "query", "export"}) {
    for (const char* flag : {"--help", "-h"}) {
      const RunResult r = runOctotrav({cmd, flag});
      EXPECT_EQ(r.exit_code, 0) << cmd;
      EXPECT_EQ(r.out.rfind(std::string("usage: octotrav ") + cmd, 0), 0u) << r.out;
    }
  }
  // Help wins over the rest of the line, bad or not.
  const RunResult r = runOctotrav({"build", "--frobnicate", "--help"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace
}  // namespace octotrav::cli_test
