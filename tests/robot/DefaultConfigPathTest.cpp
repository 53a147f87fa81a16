#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "RobotTestFiles.h"
#include "octree_trav/robot/RobotConfig.h"
#include "octree_trav/robot/internal/ConfigSearch.h"

namespace octotrav::robot {
namespace {

namespace fs = std::filesystem;

/// Runs a block in another working directory and comes back.
class WorkingDirectory {
 public:
  explicit WorkingDirectory(const fs::path& dir) : previous_(fs::current_path()) {
    fs::current_path(dir);
  }
  ~WorkingDirectory() { fs::current_path(previous_); }

 private:
  fs::path previous_;
};

TEST(DefaultRobotConfigPath, FindsTheShippedFileFromATestProgram) {
  const std::string found = defaultRobotConfigPath();
  ASSERT_FALSE(found.empty());
  EXPECT_TRUE(fs::path(found).is_absolute()) << found;
  ASSERT_TRUE(fs::is_regular_file(found)) << found;
  EXPECT_EQ(fs::path(found).filename(), "tracked_rescue.yaml");
  // A test program lives in the build tree, where no share/ is installed: it finds the
  // source tree's config/.
  const fs::path exe = internal::currentExecutablePath();
  const fs::path installed =
      exe.parent_path() / ".." / "share" / "octotrav" / "config" / "robots" / "tracked_rescue.yaml";
  if (!fs::exists(installed)) {
    EXPECT_TRUE(fs::equivalent(found, test::shippedYaml())) << found;
  }
  auto loaded = loadRobotConfig(found);
  EXPECT_TRUE(loaded.isOk()) << loaded.status().message();
}

TEST(DefaultRobotConfigPath, IgnoresTheCurrentDirectory) {
  const std::string before = defaultRobotConfigPath();
  test::TempDir dir;
  // A decoy where a lookup relative to the current directory would find it.
  dir.write("config/robots/tracked_rescue.yaml", "name: decoy\n");
  dir.write("share/octotrav/config/robots/tracked_rescue.yaml", "name: decoy\n");
  fs::create_directories(dir.path() / "bin");
  std::string inside;
  {
    WorkingDirectory cd(dir.path() / "bin");
    inside = defaultRobotConfigPath();
  }
  EXPECT_EQ(inside, before);
  EXPECT_EQ(test::readText(inside).find("decoy"), std::string::npos);
}

TEST(DefaultRobotConfigPath, InstallPrefixComesBeforeTheSourceTree) {
  test::TempDir dir;
  const std::string source = (dir.path() / "src" / "config").string();
  const std::string exe = (dir.path() / "prefix" / "bin" / "octotrav").string();
  const auto candidates = internal::robotConfigCandidates(exe, source);
  ASSERT_EQ(candidates.size(), 2u);
  const std::string installed =
      (dir.path() / "prefix" / "share" / "octotrav" / "config" / "robots" / "tracked_rescue.yaml")
          .string();
  EXPECT_EQ(candidates[0], installed);
  EXPECT_EQ(candidates[1], source + "/robots/tracked_rescue.yaml");

  // Neither exists: the first candidate, so that the loader's message names it.
  EXPECT_EQ(internal::firstExistingConfig(candidates), installed);
  // Only the source tree's.
  dir.write("src/config/robots/tracked_rescue.yaml", "name: source\n");
  EXPECT_EQ(internal::firstExistingConfig(candidates), candidates[1]);
  // Both: the installed one wins.
  dir.write("prefix/share/octotrav/config/robots/tracked_rescue.yaml", "name: installed\n");
  EXPECT_EQ(internal::firstExistingConfig(candidates), installed);

  // No source tree recorded (an installed build): only the prefix is searched.
  EXPECT_EQ(internal::robotConfigCandidates(exe, "").size(), 1u);
  EXPECT_TRUE(internal::firstExistingConfig({}).empty());
}

}  // namespace
}  // namespace octotrav::robot
