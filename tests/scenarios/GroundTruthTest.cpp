#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/GroundTruth.h"
#include "scenarios/SceneLoader.h"

using namespace octotrav::scenarios;
using octotrav::RobotParams;
using octotrav::TravState;

namespace {
Scene sceneWith(const std::string& solids) {
  const std::string text =
      "kind: rough\npath: [{x: 0, y: 0, z: 0}, {x: 1, y: 0, z: 0}]\n"
      "solids:\n  - slab: {x: [-6, 6], y: [-6, 6], top: 0.0, thickness: 0.2}\n" +
      solids;
  auto s = parseScene(text, "truth.yaml");
  EXPECT_TRUE(s.isOk()) << s.status().message();
  return std::move(*s);
}

// The cell of the column holding (x, y) whose ground is nearest to z.
const TruthCell* cellAt(const GroundTruth& g, double x, double y, double z) {
  const TruthCell* best = nullptr;
  for (const TruthCell& c : g.cells()) {
    if (std::abs(c.x - x) < 0.05 && std::abs(c.y - y) < 0.05 &&
        (!best || std::abs(c.z - z) < std::abs(best->z - z))) {
      best = &c;
    }
  }
  return best;
}

GroundTruth truthOf(const Scene& s) {
  return GroundTruth(s, RobotParams{}, 0.1,
                     [](double x, double y) { return std::abs(x) < 4.5 && std::abs(y) < 4.5; });
}
}  // namespace

TEST(GroundTruthTest, FlatFloorIsTraversableWithZeroCost) {
  const Scene s = sceneWith("");
  const GroundTruth g = truthOf(s);
  ASSERT_EQ(g.cells().size(), 90u * 90u);
  for (const TruthCell& c : g.cells()) {
    ASSERT_EQ(c.state, TravState::kTraversable);
    ASSERT_NEAR(c.t, 0.0, 1e-6);
    ASSERT_FALSE(c.border);
  }
}

TEST(GroundTruthTest, RampsAboveTheSlopeLimitAreNotTraversable) {
  const Scene s = sceneWith(
      "  - ramp: {foot: [-3, -2, 0], length: 2, width: 2, angle_deg: 20}\n"
      "  - ramp: {foot: [1, -2, 0], length: 1.5, width: 2, angle_deg: 35}\n");
  const GroundTruth g = truthOf(s);
  const TruthCell* gentle = cellAt(g, -2.05, -2.05, 0.95 * std::tan(20 * M_PI / 180));
  ASSERT_NE(gentle, nullptr);
  EXPECT_NEAR(gentle->slope_rad, 20 * M_PI / 180, 1e-3);
  EXPECT_EQ(gentle->state, TravState::kTraversable);
  // Over the slope limit every rise up the ramp between neighbouring columns is a face
  // (0.1 tan 35 = 7 cm): the ground a cell stands on is its row across the ramp, a line, no
  // plane.
  const TruthCell* steep = cellAt(g, 1.75, -2.05, 0.75 * std::tan(35 * M_PI / 180));
  ASSERT_NE(steep, nullptr);
  EXPECT_NEAR(steep->step_m, 0.1 * std::tan(35 * M_PI / 180), 1e-3);
  EXPECT_LT(steep->plane_share, 0.25f);
  EXPECT_EQ(steep->state, TravState::kNonTraversable);
  EXPECT_FLOAT_EQ(steep->t, 1.f);
}

TEST(GroundTruthTest, StepsOverTheLimitAndLowOverhangsBlock) {
  const Scene s = sceneWith(
      "  - box: {min: [2, -6, 0], max: [6, 6, 0.25]}\n"
      "  - slab: {x: [-3, -2], y: [-1, 1], top: 0.40, thickness: 0.05}\n"
      "  - box: {min: [-1, 2, 0.7], max: [1, 2.2, 0.8]}\n");
  const GroundTruth g = truthOf(s);
  const TruthCell* below_step = cellAt(g, 1.85, 0.05, 0.0);
  ASSERT_NE(below_step, nullptr);
  EXPECT_TRUE(below_step->blocked);
  EXPECT_EQ(below_step->state, TravState::kNonTraversable);
  const TruthCell* far_below = cellAt(g, 1.05, 0.05, 0.0);
  EXPECT_EQ(far_below->state, TravState::kTraversable);
  const TruthCell* under_table = cellAt(g, -2.55, 0.05, 0.0);
  ASSERT_NE(under_table, nullptr);
  EXPECT_TRUE(under_table->blocked) << "the table top is within the clearance height";
  EXPECT_EQ(under_table->tops_in_column, 2);
  const TruthCell* under_beam = cellAt(g, 0.05, 2.15, 0.0);
  ASSERT_NE(under_beam, nullptr);
  EXPECT_FALSE(under_beam->blocked) << "the beam is above the clearance height";
  EXPECT_EQ(under_beam->state, TravState::kTraversable);
  const TruthCell* on_beam = cellAt(g, 0.05, 2.15, 0.8);
  ASSERT_NE(on_beam, nullptr);
  EXPECT_EQ(on_beam->state, TravState::kNonTraversable) << "too narrow to stand on";
  EXPECT_GT(g.borderCells(), 0u);
}
