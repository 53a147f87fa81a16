#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <regex>

#include "CliTestSupport.h"
#include "octree_trav/TraversabilityMap.h"

namespace octotrav::cli_test {
namespace {

class QueryCommand : public SceneMapTest {};

TEST_F(QueryCommand, TextLinesInInputOrder) {
  const RunResult r = runOctotrav(
      {"query", map_, "0", "0", "0", "100", "100", "0", "-1", "-2", "0.02", "1.7", "0", "0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> l = lines(r.out);
  ASSERT_EQ(l.size(), 4u) << r.out;
  const std::regex known(
      R"(^-?\d+\.\d{3} -?\d+\.\d{3} -?\d+\.\d{3} (traversable|non_traversable|unknown) \d\.\d{4} \d+\.\d{6} -$)");
  // The floor voxel holding (0, 0, 0) answers with its centre; flat floor is traversable.
  EXPECT_TRUE(std::regex_match(l[0], known)) << l[0];
  EXPECT_EQ(l[0].substr(0, 30), "0.050 0.050 0.050 traversable ") << l[0];
  // Outside the mapped area: the query point itself, unknown, nan.
  EXPECT_EQ(l[1], "100.000 100.000 0.000 unknown nan nan -");
  EXPECT_EQ(l[2].substr(0, 32), "-0.950 -1.950 0.050 traversable ") << l[2];
  // Within the footprint radius of the wall: blocked.
  EXPECT_EQ(l[3].substr(0, 34), "1.750 0.050 0.050 non_traversable ") << l[3];
  EXPECT_TRUE(std::regex_match(l[3], known)) << l[3];
  EXPECT_EQ(r.err, "");
}

TEST_F(QueryCommand, JsonOneObjectALine) {
  const RunResult r = runOctotrav({"query", "--json", map_, "0", "0", "0", "100", "100", "0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> l = lines(r.out);
  ASSERT_EQ(l.size(), 2u) << r.out;
  const std::regex known(
      R"re(^\{"x":0\.050,"y":0\.050,"z":0\.050,"state":"traversable","t":\d\.\d{4},"sigma2":\d+\.\d{6},"flags":\[\]\}$)re");
  EXPECT_TRUE(std::regex_match(l[0], known)) << l[0];
  EXPECT_EQ(
      l[1],
      R"({"x":100.000,"y":100.000,"z":0.000,"state":"unknown","t":null,"sigma2":null,"flags":[]})");
}

TEST_F(QueryCommand, TouchedFlagInTextAndJson) {
  // Touch the floor through the core, as the tactile layer does, and save the map again.
  Result<std::unique_ptr<TraversabilityMap>> map = TraversabilityMap::load(map_, RobotParams{});
  ASSERT_TRUE(map.isOk()) << map.status().message();
  TouchObservation touch;
  touch.x = 0.05;
  touch.y = 0.05;
  touch.z = 0.1;
  touch.stamp_s = 12.0;
  Result<TouchStats> touched = map.value()->applyTouches({touch});
  ASSERT_TRUE(touched.isOk()) << touched.status().message();
  ASSERT_GT(touched->touched, 0u);
  const std::string path = dir_.file("touched.ot");
  ASSERT_TRUE(map.value()->save(path).isOk());

  const RunResult text = runOctotrav({"query", path, "0", "0", "0", "-1", "-2", "0"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  const std::vector<std::string> l = lines(text.out);
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0].substr(0, 18), "0.050 0.050 0.050 ") << l[0];
  EXPECT_EQ(l[0].substr(l[0].size() - 8), " touched") << l[0];
  EXPECT_EQ(l[1].substr(l[1].size() - 2), " -") << l[1];
  const RunResult json = runOctotrav({"query", "--json", path, "0", "0", "0"});
  ASSERT_EQ(json.exit_code, 0) << json.err;
  EXPECT_NE(json.out.find(R"("flags":["touched"]})"), std::string::npos) << json.out;
}

TEST_F(QueryCommand, BadPointsFailTheWholeCommand) {
  const std::vector<std::vector<std::string>> bad = {
      {"query", map_, "0", "0", "nan"},
      {"query", map_, "0", "0", "inf"},
      {"query", map_, "0", "0", "abc"},
      {"query", map_, "0", "0", "1e999"},
      {"query", map_, "0", "0", "0", "1", "1"},  // five numbers
      {"query", map_, "0", "0"},
      {"query", map_},
      {"query", map_, "0", "0", "0", "1e7", "0", "0"},  // second point out of the octree's range
  };
  for (const auto& args : bad) {
    const RunResult r = runOctotrav(args);
    EXPECT_EQ(r.exit_code, 2) << args.size() << " args: " << r.out << r.err;
    EXPECT_EQ(r.out, "") << "nothing printed when one point is bad";
    EXPECT_FALSE(r.err.empty());
  }
  const RunResult range = runOctotrav({"query", map_, "0", "0", "0", "1e7", "0", "0"});
  EXPECT_NE(range.err.find("range"), std::string::npos) << range.err;
  const RunResult count = runOctotrav({"query", map_, "0", "0", "0", "1", "1"});
  EXPECT_NE(count.err.find("multiple of three"), std::string::npos) << count.err;
}

TEST_F(QueryCommand, MissingAndNonMapFiles) {
  const RunResult missing = runOctotrav({"query", dir_.file("none.ot"), "0", "0", "0"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("none.ot"), std::string::npos) << missing.err;

  writeText(dir_.file("text.ot"), "this is not an octree\n");
  const RunResult text = runOctotrav({"query", dir_.file("text.ot"), "0", "0", "0"});
  EXPECT_EQ(text.exit_code, 2);
  EXPECT_FALSE(text.err.empty());

  // A plain OctoMap OcTree is a valid .ot, but not a traversability map.
  octomap::OcTree plain(0.1);
  plain.updateNode(octomap::point3d(0, 0, 0), true);
  ASSERT_TRUE(plain.write(dir_.file("plain.ot")));
  const RunResult other = runOctotrav({"query", dir_.file("plain.ot"), "0", "0", "0"});
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("OcTree"), std::string::npos) << other.err;
  EXPECT_EQ(other.out, "");
}

}  // namespace
}  // namespace octotrav::cli_test
