// The ROS 2 options of octotrav-server: parsed into what the server uses, bad values named.
// The exit code 2 of the program on a bad value is checked with the real program as well.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "server/ServerOptions.h"

namespace octotrav::server {
namespace {

TEST(Ros2Options, ParsesEveryRos2Option) {
  auto o = ServerOptions::parse({"--cloud-topic", "/ouster/points", "--map-frame", "world",
                                 "--floors", "ground:0,deck:3.5", "--pose-topic", "odom_pose",
                                 "--pose-frame", "base_footprint", "--tf-wait", "1.5",
                                 "--grid-rate", "2", "--marker-rate", "0"});
  ASSERT_TRUE(o) << o.status().message();
  EXPECT_EQ(o->ros2.cloud_topic, "/ouster/points");
  EXPECT_EQ(o->map_frame, "world");
  ASSERT_EQ(o->ros2.floors.size(), 2u);
  EXPECT_EQ(o->ros2.floors[1].name, "deck");
  EXPECT_DOUBLE_EQ(o->ros2.floors[1].height, 3.5);
  EXPECT_EQ(o->ros2.pose_topic, "odom_pose");
  EXPECT_EQ(o->ros2.pose_frame, "base_footprint");
  EXPECT_DOUBLE_EQ(o->ros2.tf_wait_s, 1.5);
  EXPECT_DOUBLE_EQ(o->ros2.grid_rate_hz, 2.0);
  EXPECT_DOUBLE_EQ(o->ros2.marker_rate_hz, 0.0);
}

TEST(Ros2Options, Defaults) {
  auto o = ServerOptions::parse({});
  ASSERT_TRUE(o);
  EXPECT_EQ(o->map_frame, "map");
  EXPECT_TRUE(o->ros2.cloud_topic.empty());
  EXPECT_TRUE(o->ros2.floors.empty());
  EXPECT_EQ(o->ros2.pose_frame, "base_link");
  EXPECT_DOUBLE_EQ(o->ros2.tf_wait_s, 0.5);
  EXPECT_DOUBLE_EQ(o->ros2.grid_rate_hz, 1.0);
}

TEST(Ros2Options, BadValuesAreNamed) {
  auto expectRefused = [](std::vector<std::string> args, const std::string& needle) {
    auto o = ServerOptions::parse(args);
    ASSERT_FALSE(o) << needle;
    EXPECT_NE(o.status().message().find(needle), std::string::npos) << o.status().message();
  };
  expectRefused({"--cloud-topic", "rt/velodyne_points"}, "starts with 'rt/'");
  expectRefused({"--cloud-topic", "a//b"}, "'a//b' has an empty token");
  expectRefused({"--cloud-topic", "points/"}, "ends with '/'");
  expectRefused({"--cloud-topic", "my-points"}, "the character '-'");
  expectRefused({"--cloud-topic", "3d/points"}, "starting with a digit");
  expectRefused({"--cloud-topic", ""}, "is empty");
  expectRefused({"--pose-topic", "a b"}, "--pose-topic 'a b'");
  expectRefused({"--map-frame", "/map"}, "--map-frame '/map' starts with '/'");
  expectRefused({"--map-frame", "my map"}, "white space");
  expectRefused({"--floors", "ground"}, "--floors: 'ground' is not NAME:HEIGHT");
  expectRefused({"--floors", "a:1,a:2"}, "given twice");
  expectRefused({"--tf-wait", "-1"}, "--tf-wait '-1'");
  expectRefused({"--tf-wait", "61"}, "[0, 60]");
  expectRefused({"--grid-rate", "fast"}, "--grid-rate 'fast'");
  expectRefused({"--marker-rate", "1000"}, "--marker-rate '1000'");
  expectRefused({"--pose-topic", "p", "--pose-frame", "map"}, "is the map frame itself");
  expectRefused({"--floors"}, "--floors needs a value");
}

// The program itself: a bad value is a usage error (exit 2) with the message on stderr.
TEST(Ros2Options, ServerExitsWithTwoOnABadValue) {
  const std::string cmd = std::string(OCTOTRAV_SERVER_PATH) +
                          " --floors ground:high 2>&1 | grep -q \"height 'high' of floor\"";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << "message on stderr";
  const int rc = std::system(
      (std::string(OCTOTRAV_SERVER_PATH) + " --cloud-topic rt/points >/dev/null 2>&1").c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  const int help = std::system(
      (std::string(OCTOTRAV_SERVER_PATH) + " --help | grep -q -- '--cloud-topic NAME'").c_str());
  EXPECT_EQ(help, 0) << "--help lists the ROS 2 options";
}

}  // namespace
}  // namespace octotrav::server
