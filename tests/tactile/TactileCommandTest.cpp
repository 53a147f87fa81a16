#include "tactile_layer/TactileCommand.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <sstream>

#include "TactileTestSupport.h"
#include "TempDir.h"
#include "tactile_layer/SequenceRecords.h"
#include "tactile_layer/TactileRecords.h"

namespace octotrav::tactile {
namespace {

bool exists(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && st.st_size > 0;
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
}

int run(std::vector<std::string> args) {
  args.insert(args.begin(), "tactile");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return tactileCommandMain(static_cast<int>(argv.size()), argv.data());
}

class TactileCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    params_ = test::shippedParams();
    dir_ = tmp_.str();
    RobotFrame f;
    ModuleFrame chassis = test::uniformFrame(params_, "chassis", 1.0, 40);
    chassis.raw[100] = 106;
    f.modules.push_back(chassis);
    f.modules.push_back(test::uniformFrame(params_, "fr_bottom", 1.0, 80));
    frame_file_ = dir_ + "/frame.csv";
    ASSERT_TRUE(TactileRecords::writeTactile(frame_file_, {f}).isOk());
  }
  RobotParams params_;
  octotrav::test::TempDir tmp_;
  std::string dir_;
  std::string frame_file_;
};

TEST_F(TactileCommandTest, RendersTheFilesOfARecordedFrame) {
  const std::string out = dir_ + "/out";
  ::testing::internal::CaptureStdout();
  const int rc = run({"render", frame_file_, "--out", out, "--method", "linear", "--robot",
                      robot::defaultRobotConfigPath()});
  const std::string stdout_text = ::testing::internal::GetCapturedStdout();
  ASSERT_EQ(rc, 0);
  for (const char* f : {"pressure.png", "profile.png", "profile.csv", "pressure_chassis.csv",
                        "pressure_fr_bottom.csv"}) {
    EXPECT_TRUE(exists(out + "/" + f)) << f;
    EXPECT_NE(stdout_text.find(out + "/" + f), std::string::npos) << f;
  }
  std::ifstream grid(out + "/pressure_chassis.csv");
  std::string line;
  int rows = 0;
  while (std::getline(grid, line))
    if (!line.empty() && line[0] != '#') ++rows;
  EXPECT_EQ(rows, 57);
}

TEST_F(TactileCommandTest, BadUsageAndBadInputExitWithTwo) {
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(run({"render", frame_file_, "--out", dir_ + "/o", "--method", "spline"}), 2);
  EXPECT_EQ(run({"render", frame_file_}), 2);
  EXPECT_EQ(run({"render", dir_ + "/missing.csv", "--out", dir_ + "/o"}), 2);
  EXPECT_EQ(run({"paint"}), 2);
  EXPECT_EQ(run({}), 2);
  writeText(dir_ + "/bad.csv", "stamp,module,rows,cols,values\n1.0,02:0c:7a:00:00:01,15,15,1 x\n");
  EXPECT_EQ(run({"render", dir_ + "/bad.csv", "--out", dir_ + "/o"}), 2);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("spline"), std::string::npos);
  EXPECT_NE(err.find("--out"), std::string::npos);
  EXPECT_NE(err.find("missing.csv"), std::string::npos);
  EXPECT_NE(err.find("line 2"), std::string::npos) << err;
}

TEST_F(TactileCommandTest, HelpGoesToStdoutWithExitZero) {
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(run({"render", "--help"}), 0);
  EXPECT_EQ(run({"--help"}), 0);
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_NE(out.find("usage: octotrav tactile render"), std::string::npos);
}

TEST(TactileRecords, GroupsLinesIntoRobotFrames) {
  auto frames = TactileRecords::parseTactile(
      "stamp,module,rows,cols,values\n"
      "1.0,aa,1,2,1 2\n1.01,bb,1,2,3 4\n"
      "2.0,aa,1,2,5 6\n2.0,bb,1,2,7\n",
      "t.csv");
  ASSERT_TRUE(frames.isOk()) << frames.status().message();
  ASSERT_EQ(frames->size(), 2u);
  EXPECT_EQ((*frames)[0].modules.size(), 2u);
  EXPECT_EQ((*frames)[1].modules[1].raw.size(), 1u);  // read as it is: refused later
  auto bad = TactileRecords::parseTactile("stamp,module,values\n", "t.csv");
  ASSERT_FALSE(bad.isOk());
  EXPECT_NE(bad.status().message().find("header must be"), std::string::npos);
}

class SequenceRecordsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    params_ = test::shippedParams();
    dir_ = tmp_.str();
  }
  RobotParams params_;
  octotrav::test::TempDir tmp_;
  std::string dir_;
};

TEST_F(SequenceRecordsTest, AFolderWithoutTactileRecordsIsLeftAlone) {
  auto map = test::flatGroundMap(params_);
  const uint64_t rev = map->revision();
  auto st = fuseSequenceRecords(dir_, params_, *map);
  ASSERT_TRUE(st.isOk());
  EXPECT_EQ(st->frames, 0u);
  EXPECT_EQ(map->revision(), rev);
}

TEST_F(SequenceRecordsTest, FusesTactileFlipperAndPoseRecords) {
  auto map = test::flatGroundMap(params_);
  std::vector<RobotFrame> frames(3);
  for (int k = 0; k < 3; ++k) {
    frames[k].modules.push_back(test::uniformFrame(params_, "chassis", 1.0 + k, 100));
    frames[k].modules.push_back(test::uniformFrame(params_, "fl_bottom", 1.0 + k, 100));
  }
  frames.push_back(frames[2]);  // recorded twice: duplicates
  ModuleFrame wrong = test::uniformFrame(params_, "chassis", 5.0, 100);
  wrong.rows = wrong.cols = 14;
  wrong.raw.resize(196);
  frames.push_back(RobotFrame{{wrong}});
  ASSERT_TRUE(TactileRecords::writeTactile(dir_ + "/tactile.csv", frames).isOk());
  std::string poses = "stamp,x,y,z,qw,qx,qy,qz\n", flippers = "stamp,fl,fr,bl,br\n";
  for (int k = 0; k <= 12; ++k) {
    poses += std::to_string(0.5 * k) + ",0.5,0,0.15,1,0,0,0\n";
    flippers += std::to_string(0.5 * k) + ",0,0,0,0\n";
  }
  writeText(dir_ + "/base_poses.csv", poses);
  writeText(dir_ + "/flippers.csv", flippers);
  auto st = fuseSequenceRecords(dir_, params_, *map);
  ASSERT_TRUE(st.isOk()) << st.status().message();
  EXPECT_EQ(st->frames, 9u);
  EXPECT_EQ(st->duplicates, 2u);
  EXPECT_EQ(st->refused, 1u);
  EXPECT_EQ(st->contacts, 3u * (225u + 16u));
  EXPECT_GT(st->touched, 0u);
  EXPECT_EQ(st->filled, 0u);
  EXPECT_NE(st->summary.find("1 wrong size"), std::string::npos) << st->summary;
  EXPECT_EQ(map->query(0.5, 0.0, 0.05).touch_count, 3);
}

TEST_F(SequenceRecordsTest, TactileRecordsWithoutBasePosesAreRefused) {
  auto map = test::flatGroundMap(params_);
  ASSERT_TRUE(
      TactileRecords::writeTactile(dir_ + "/tactile.csv",
                                   {RobotFrame{{test::uniformFrame(params_, "chassis", 1.0, 100)}}})
          .isOk());
  auto st = fuseSequenceRecords(dir_, params_, *map);
  ASSERT_FALSE(st.isOk());
  EXPECT_NE(st.status().message().find("base_poses.csv"), std::string::npos);
  writeText(dir_ + "/base_poses.csv", "stamp,x,y,z,qw,qx,qy,qz\n0,0,0,0,2,0,0,0\n");
  st = fuseSequenceRecords(dir_, params_, *map);
  ASSERT_FALSE(st.isOk());
  EXPECT_NE(st.status().message().find("line 2"), std::string::npos) << st.status().message();
  EXPECT_EQ(map->counts().touched, 0u);
}

}  // namespace
}  // namespace octotrav::tactile
