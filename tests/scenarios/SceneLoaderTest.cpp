#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/SceneFiles.h"
#include "scenarios/SceneLoader.h"

using namespace octotrav::scenarios;

namespace {
const char* kMinimal = R"(
kind: traversable
resolution_m: 0.1
path:
  - {x: 0, y: 0, z: 0, speed: 2.0}
  - {x: 4, y: 0, z: 0}
solids:
  - slab: {x: [-5, 5], y: [-5, 5], top: 0.0, thickness: 0.2}
  - ramp: {foot: [1, 0, 0], length: 2, width: 1, angle_deg: 10}
  - stairs: {foot: [1, 3, 0], steps: 3, rise: 0.1, run: 0.3, width: 1}
  - cylinder: {centre: [0, -3], radius: 0.2, z: [0, 1]}
  - box: {centre: [3, 3, 0.5], size: [1, 1, 1], yaw_deg: 30}
  - rubble: {min: [-4, -4], max: [-2, -2], count: 10, seed: 3, size_min: [0.1, 0.1, 0.1],
             size_max: [0.3, 0.3, 0.3]}
)";

std::string withLine(const std::string& line) { return std::string(kMinimal) + line + "\n"; }
}  // namespace

TEST(SceneLoaderTest, ReadsEverySolidAndTheKindsFixedExpectations) {
  auto s = parseScene(kMinimal, "mini.yaml");
  ASSERT_TRUE(s.isOk()) << s.status().message();
  EXPECT_EQ(s->name, "mini");
  EXPECT_EQ(s->kind, SceneKind::kTraversable);
  EXPECT_DOUBLE_EQ(s->resolution_m, 0.1);
  EXPECT_EQ(s->solids->solidCount(), 1u + 1u + 3u + 1u + 1u + 10u);
  EXPECT_NEAR(s->path.duration(), 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(s->expect.f1_min, 0.95);
  EXPECT_DOUBLE_EQ(s->expect.coverage_min, 0.90);
  EXPECT_DOUBLE_EQ(s->expect.unsafe_rate_max, 0.005);
  ASSERT_EQ(s->levels.size(), 1u);
}

TEST(SceneLoaderTest, AFileMayTightenButNeverLoosen) {
  auto strict = parseScene(withLine("expect: {f1_min: 0.99, unsafe_rate_max: 0.001}"), "s.yaml");
  ASSERT_TRUE(strict.isOk()) << strict.status().message();
  EXPECT_DOUBLE_EQ(strict->expect.f1_min, 0.99);
  EXPECT_DOUBLE_EQ(strict->expect.unsafe_rate_max, 0.001);
  auto loose = parseScene(withLine("expect: {f1_min: 0.5}"), "l.yaml");
  ASSERT_FALSE(loose.isOk());
  EXPECT_NE(loose.status().message().find("f1_min"), std::string::npos);
  EXPECT_NE(loose.status().message().find("looser"), std::string::npos);
  auto unsafe = parseScene(withLine("expect: {unsafe_rate_max: 0.05}"), "u.yaml");
  EXPECT_FALSE(unsafe.isOk());
  auto narrow = parseScene(withLine("score_radius_m: 2.0"), "n.yaml");
  EXPECT_FALSE(narrow.isOk()) << "a traversable scene is scored at least 5 m around its path";
}

TEST(SceneLoaderTest, BadInputIsRefusedWithTheKeyNamed) {
  struct Case {
    std::string text, key;
  };
  const std::vector<Case> cases = {
      {"kind: traversable\npath: [{x: 0, y: 0}]\nsolids: [{box: {min: [0,0,0], max: [1,1,1]}}]",
       "path"},
      {"kind: wobbly\npath: [{x: 0, y: 0}, {x: 1, y: 0}]\nsolids: []", "kind"},
      {"kind: traversable\npath: [{x: 0, y: 0}, {x: 1, y: 0}]\nsolids: [{blob: {}}]", "blob"},
      {"kind: traversable\npath: [{x: 0, y: 0, speed: -1}, {x: 1, y: 0}]\n"
       "solids: [{box: {min: [0,0,0], max: [1,1,1]}}]",
       "speed"},
      {"kind: traversable\npath: [{x: 0, y: 0}, {x: abc, y: 0}]\n"
       "solids: [{box: {min: [0,0,0], max: [1,1,1]}}]",
       "path.x"},
      {"kind: traversable\npath: [{x: 0, y: 0}, {x: 1, y: 0}]\n"
       "solids: [{box: {min: [0,0,0], max: [1,1]}}]",
       "max"},
      {"kind: [unclosed", "YAML"},
  };
  for (const Case& c : cases) {
    auto s = parseScene(c.text, "bad.yaml");
    ASSERT_FALSE(s.isOk()) << c.text;
    EXPECT_NE(s.status().message().find(c.key), std::string::npos)
        << "'" << s.status().message() << "' should name " << c.key;
    EXPECT_NE(s.status().message().find("bad.yaml"), std::string::npos);
  }
  EXPECT_FALSE(loadScene("no/such/scene.yaml").isOk());
}

TEST(SceneLoaderTest, EveryShippedSceneLoads) {
  const auto files = listSceneFiles();
  ASSERT_GE(files.size(), 16u);
  for (const std::string& f : files) {
    auto s = loadScene(f);
    EXPECT_TRUE(s.isOk()) << f << ": " << s.status().message();
  }
  EXPECT_FALSE(resolveSceneFile("flat_floor").empty());
  EXPECT_TRUE(resolveSceneFile("no_such_scene").empty());
}
