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

TEST(SceneLoaderTest, SlabsWithHolesTablesAndSurfaceTags) {
  auto s = parseScene(
      "kind: generated\npath: [{x: 0, y: 0}, {x: 1, y: 0}]\n"
      "expect: {hazard_recall_min: 0.95, deck_f1_min: 0.97}\n"
      "solids:\n"
      "  - slab: {x: [0, 4], y: [0, 4], top: 2.0, thickness: 0.05, surface: deck,\n"
      "           holes: [{x: [1, 2], y: [1, 2]}]}\n"
      "  - table: {x: [5, 6], y: [0, 1], top: 0.5, thickness: 0.04}\n"
      "  - box: {min: [7, 0, 0], max: [8, 1, 0.1], surface: floor}\n",
      "tagged.yaml");
  ASSERT_TRUE(s.isOk()) << s.status().message();
  EXPECT_EQ(s->expect.hazard_recall_min, 0.95);
  EXPECT_EQ(s->expect.kind_f1_min[static_cast<int>(SurfaceKind::kDeck)], 0.97);
  EXPECT_EQ(s->expect.kind_f1_min[static_cast<int>(SurfaceKind::kFloor)], 0.95)
      << "the fixed targets of a generated world";
  // The slab around its hole: nothing in the hole's column, the deck's top beside it.
  EXPECT_TRUE(s->solids->columnSpans(1.5, 1.5).empty());
  const auto beside = s->solids->columnSpans(0.5, 1.5);
  ASSERT_EQ(beside.size(), 1u);
  EXPECT_DOUBLE_EQ(beside[0].lo, 1.95);
  EXPECT_EQ(s->surfaces.at(static_cast<std::size_t>(beside[0].top_solid)), SurfaceKind::kDeck);
  // The table: a top on four legs, the legs never ground.
  const auto leg = s->solids->columnSpans(5.05, 0.05);
  ASSERT_EQ(leg.size(), 1u);
  EXPECT_DOUBLE_EQ(leg[0].lo, 0.0);
  EXPECT_DOUBLE_EQ(leg[0].hi, 0.5);
  EXPECT_EQ(s->surfaces.at(static_cast<std::size_t>(leg[0].top_solid)), SurfaceKind::kOther);
  EXPECT_TRUE(s->solids->columnSpans(5.5, 0.5).size() == 1u &&
              s->solids->columnSpans(5.5, 0.5)[0].lo > 0.45)
      << "free under the table top";
  const auto kerb = s->solids->columnSpans(7.5, 0.5);
  EXPECT_EQ(s->surfaces.at(static_cast<std::size_t>(kerb.at(0).top_solid)), SurfaceKind::kFloor);

  for (const char* bad : {"  - slab: {x: [0, 4], y: [0, 4], top: 0, thickness: 0.1, "
                          "holes: [{x: [3, 5], y: [1, 2]}]}\n",
                          "  - box: {min: [0, 0, 0], max: [1, 1, 1], surface: near_hazard}\n",
                          "  - table: {x: [0, 0.1], y: [0, 1], top: 0.5, thickness: 0.04}\n"}) {
    auto r =
        parseScene(std::string("kind: rough\npath: [{x: 0, y: 0}, {x: 1, y: 0}]\nsolids:\n") + bad,
                   "bad.yaml");
    EXPECT_FALSE(r.isOk()) << bad;
  }
  auto loose = parseScene(
      "kind: generated\npath: [{x: 0, y: 0}, {x: 1, y: 0}]\nexpect: {ramp_f1_min: 0.5}\n"
      "solids: [{box: {min: [0,0,0], max: [1,1,1]}}]\n",
      "loose.yaml");
  ASSERT_FALSE(loose.isOk());
  EXPECT_NE(loose.status().message().find("ramp_f1_min"), std::string::npos);
}
