#include <gtest/gtest.h>

#include "CliTestSupport.h"

namespace octotrav::cli_test {
namespace {

TEST(InfoCommand, PrintsResolutionBoundsAndCounts) {
  TempDir dir;
  buildSceneMap(dir, dir.file("m.ot"));
  const RunResult r = runOctotrav({"info", dir.file("m.ot")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(keyValue(r.out, "tree_type"), "TravOcTree");
  EXPECT_EQ(keyValue(r.out, "resolution_m"), "0.1");
  for (const char* key : {"bounds_min_m", "bounds_max_m", "leaf_nodes", "free_voxels",
                          "occupied_voxels", "unknown_voxels", "surface_voxels", "traversable",
                          "non_traversable", "unknown_surface", "touched"}) {
    EXPECT_FALSE(keyValue(r.out, key).empty()) << key << " missing in:\n" << r.out;
  }
  const std::size_t surface = std::stoul(keyValue(r.out, "surface_voxels"));
  EXPECT_GT(surface, 100u);
  EXPECT_EQ(std::stoul(keyValue(r.out, "traversable")) +
                std::stoul(keyValue(r.out, "non_traversable")) +
                std::stoul(keyValue(r.out, "unknown_surface")),
            surface);
  EXPECT_GT(std::stoul(keyValue(r.out, "traversable")), 0u);
  EXPECT_GT(std::stoul(keyValue(r.out, "non_traversable")), 0u);
  EXPECT_EQ(keyValue(r.out, "touched"), "0");
  EXPECT_EQ(r.err, "");
}

TEST(InfoCommand, TruncatedMapIsRefusedWithTheCoresMessage) {
  TempDir dir;
  buildSceneMap(dir, dir.file("m.ot"));
  const std::string full = readText(dir.file("m.ot"));
  writeText(dir.file("cut.ot"), full.substr(0, full.size() * 2 / 3));
  const RunResult r = runOctotrav({"info", dir.file("cut.ot")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cut.ot"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST(InfoCommand, UsageErrors) {
  EXPECT_EQ(runOctotrav({"info"}).exit_code, 2);
  EXPECT_EQ(runOctotrav({"info", "a.ot", "b.ot"}).exit_code, 2);
  EXPECT_EQ(runOctotrav({"info", "--bogus", "a.ot"}).exit_code, 2);
}

}  // namespace
}  // namespace octotrav::cli_test
