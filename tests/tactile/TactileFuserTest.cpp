#include "tactile_layer/TactileFuser.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

#include "TactileTestSupport.h"

namespace octotrav::tactile {
namespace {

using Column = std::pair<int, int>;

// The robot stands at (0.53, -0.27) facing +x, on ground whose top face is at z = 0.05 m.
constexpr double kX = 0.53, kY = -0.27;

class TactileFuserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    params_ = test::shippedParams();
    auto f = TactileFuser::create(params_, test::shippedModel(params_));
    ASSERT_TRUE(f.isOk()) << f.status().message();
    fuser_ = std::move(f.value());
    // base_link is 0.10 m above the ground it stands on.
    // Standing still: a pose every 0.5 s over 20 s.
    for (int k = 0; k <= 40; ++k) {
      ASSERT_TRUE(poses_.add(0.5 * k, {kX, kY, 0.15}, Eigen::Quaterniond::Identity()).isOk());
      ASSERT_TRUE(flippers_still_.add(0.5 * k, {0, 0, 0, 0}).isOk());
    }
  }

  RobotFrame chassisFrame(double stamp, double raw = 100) const {
    RobotFrame f;
    f.modules.push_back(test::uniformFrame(params_, "chassis", stamp, raw));
    return f;
  }

  // The columns under the chassis pad, by hand: contact points span x = +-0.189 m and
  // y = +-0.14233 m around the robot at a pitch (0.027 m, 0.0203 m) finer than the voxels
  // (0.05 m), so every voxel column from floor((kX - 0.189) / 0.05) = 6 to
  // floor((kX + 0.189) / 0.05) = 14 and from floor((kY - 0.14233) / 0.05) = -9 to
  // floor((kY + 0.14233) / 0.05) = -3 is pressed: 9 x 7 = 63 columns.
  static std::set<Column> footprintColumns() {
    std::set<Column> s;
    for (int i = 6; i <= 14; ++i)
      for (int j = -9; j <= -3; ++j) s.insert({i, j});
    return s;
  }

  static std::set<std::tuple<int, int, int>> touchedVoxels(const TraversabilityMap& map) {
    std::set<std::tuple<int, int, int>> out;
    for (auto it = map.tree().begin_leafs(), end = map.tree().end_leafs(); it != end; ++it) {
      if (!it->isTouched()) continue;
      const octomap::OcTreeKey k = it.getKey();
      out.insert({k[0] - 32768, k[1] - 32768, k[2] - 32768});
    }
    return out;
  }

  RobotParams params_;
  std::unique_ptr<TactileFuser> fuser_;
  PoseBuffer poses_;
  FlipperBuffer flippers_;        // none recorded
  FlipperBuffer flippers_still_;  // all four at 0 deg
};

TEST_F(TactileFuserTest, ChassisContactsMarkExactlyTheVoxelsUnderTheFootprint) {
  auto map = test::flatGroundMap(params_);
  ASSERT_EQ(map->resolution(), 0.05);
  auto st = fuser_->fuse(chassisFrame(1.0), poses_, flippers_, *map);
  ASSERT_TRUE(st.isOk()) << st.status().message();
  EXPECT_EQ(st->frames, 1u);
  EXPECT_EQ(st->accepted, 1u);
  EXPECT_EQ(st->contacts, 225u);
  EXPECT_EQ(st->touches, 63u);
  EXPECT_EQ(st->touched, 63u);
  EXPECT_EQ(st->filled, 0u);
  std::set<std::tuple<int, int, int>> expected;
  for (const auto& c : footprintColumns()) expected.insert({c.first, c.second, 0});  // z 0..0.05
  EXPECT_EQ(touchedVoxels(*map), expected);
  const VoxelAnswer a = map->query(kX, kY, 0.05);
  ASSERT_TRUE(a.found);
  EXPECT_TRUE(a.flags & kFlagTouched);
  EXPECT_EQ(a.touch_count, 1);
  EXPECT_EQ(map->counts().touched, 63u);
}

TEST_F(TactileFuserTest, ContactsBelowThePressureThresholdAreNotFused) {
  auto map = test::flatGroundMap(params_);
  // Raw 60 is 1.1-1.8 kPa in every zone: under the 2 kPa threshold.
  auto st = fuser_->fuse(chassisFrame(1.0, 60), poses_, flippers_, *map);
  ASSERT_TRUE(st.isOk());
  EXPECT_EQ(st->contacts, 0u);
  EXPECT_TRUE(touchedVoxels(*map).empty());
}

TEST_F(TactileFuserTest, OneTouchAndTenTouchesGiveTheDocumentedVariance) {
  auto map = test::flatGroundMap(params_);
  const VoxelAnswer before = map->query(kX, kY, 0.05);
  ASSERT_TRUE(before.found);
  const double s0 = before.sigma2, tv = params_.tactile_variance;
  ASSERT_TRUE(std::isfinite(s0) && s0 > 0);
  ASSERT_TRUE(fuser_->fuse(chassisFrame(1.0), poses_, flippers_, *map).isOk());
  const VoxelAnswer one = map->query(kX, kY, 0.05);
  EXPECT_EQ(one.touch_count, 1);
  // Voxels keep sigma2 to a relative 2^-12 (TravOcTreeNode::quantiseSigma2), s0 as well.
  const double s1 = 1.0 / (1.0 / s0 + 1.0 / tv);
  EXPECT_NEAR(one.sigma2, s1, s1 / 2048);
  for (int k = 2; k <= 10; ++k)
    ASSERT_TRUE(fuser_->fuse(chassisFrame(k), poses_, flippers_, *map).isOk());
  const VoxelAnswer ten = map->query(kX, kY, 0.05);
  EXPECT_EQ(ten.touch_count, 10);
  const double s10 = 1.0 / (1.0 / s0 + 10.0 / tv);
  EXPECT_NEAR(ten.sigma2, s10, s10 / 2048);
  // t moves towards tactile_t (0, traversable) with the same weights.
  EXPECT_LE(ten.t, one.t + 1e-6);
  EXPECT_EQ(ten.state, TravState::kTraversable);
}

TEST_F(TactileFuserTest, ARepeatedFrameIsCountedAsADuplicateAndChangesNothing) {
  auto map = test::flatGroundMap(params_);
  ASSERT_TRUE(fuser_->fuse(chassisFrame(1.0), poses_, flippers_, *map).isOk());
  const VoxelAnswer a = map->query(kX, kY, 0.05);
  const uint64_t rev = map->revision();
  auto again = fuser_->fuse(chassisFrame(1.0), poses_, flippers_, *map);
  ASSERT_TRUE(again.isOk());
  EXPECT_EQ(again->duplicates, 1u);
  EXPECT_EQ(again->touches, 0u);
  EXPECT_EQ(map->revision(), rev);
  const VoxelAnswer b = map->query(kX, kY, 0.05);
  EXPECT_EQ(b.touch_count, a.touch_count);
  EXPECT_EQ(b.sigma2, a.sigma2);
  EXPECT_EQ(fuser_->totals().duplicates, 1u);
  EXPECT_EQ(fuser_->totals().frames, 2u);
}

TEST_F(TactileFuserTest, FillsTheBlindSpotUnderTheRobot) {
  // No LiDAR ground under the robot (the body hides it); the pad sits on the ground's top layer.
  auto map = test::flatGroundMap(params_, kX - 0.3, kX + 0.3, kY - 0.25, kY + 0.25);
  // Nothing measured there: at most a prediction from the ground around (flag inferred).
  const VoxelAnswer before = map->query(kX, kY, 0.05);
  ASSERT_TRUE(!before.found || (before.flags & kFlagInferred));
  ASSERT_EQ(map->index().find(before.key), nullptr);
  PoseBuffer low;
  ASSERT_TRUE(low.add(0.9, {kX, kY, 0.085}, Eigen::Quaterniond::Identity()).isOk());
  ASSERT_TRUE(low.add(1.1, {kX, kY, 0.085}, Eigen::Quaterniond::Identity()).isOk());
  auto st = fuser_->fuse(chassisFrame(1.0), low, flippers_, *map);
  ASSERT_TRUE(st.isOk()) << st.status().message();
  EXPECT_EQ(st->filled, 63u);
  EXPECT_EQ(st->touched, 63u);
  std::set<std::tuple<int, int, int>> expected;
  for (const auto& c : footprintColumns()) expected.insert({c.first, c.second, 0});
  EXPECT_EQ(touchedVoxels(*map), expected);
  const VoxelAnswer a = map->query(kX, kY, 0.05);
  ASSERT_TRUE(a.found);
  EXPECT_TRUE(a.flags & kFlagFilled);
  EXPECT_TRUE(a.flags & kFlagTouched);
  EXPECT_NEAR(a.z, 0.025, 1e-6);
}

TEST_F(TactileFuserTest, RefusesAndCountsFramesWithNoPoseOrFlipperAngle) {
  auto map = test::flatGroundMap(params_);
  RobotFrame f;
  f.modules.push_back(test::uniformFrame(params_, "chassis", 500.0, 100));
  auto st = fuser_->fuse(f, poses_, flippers_, *map);
  ASSERT_TRUE(st.isOk());
  EXPECT_EQ(st->refused, 1u);
  EXPECT_EQ(st->reasons.no_pose, 1u);
  ASSERT_EQ(st->messages.size(), 1u);
  EXPECT_NE(st->messages[0].find("no base pose near 500"), std::string::npos) << st->messages[0];

  RobotFrame g;
  g.modules.push_back(test::uniformFrame(params_, "fl_bottom", 2.0, 100));
  st = fuser_->fuse(g, poses_, flippers_, *map);
  ASSERT_TRUE(st.isOk());
  EXPECT_EQ(st->reasons.no_flipper_angle, 1u);
  EXPECT_TRUE(touchedVoxels(*map).empty());

  RobotFrame h;
  h.modules.push_back(test::uniformFrame(params_, "chassis", 3.0, 100));
  h.modules.back().module_id = "ff:ff:ff:ff:ff:ff";
  h.modules.push_back(test::uniformFrame(params_, "fl_top", 3.0, 100));
  h.modules.back().raw.resize(9);
  st = fuser_->fuse(h, poses_, flippers_, *map);
  ASSERT_TRUE(st.isOk());
  EXPECT_EQ(st->reasons.unknown_module, 1u);
  EXPECT_EQ(st->reasons.wrong_size, 1u);
  EXPECT_EQ(fuser_->totals().refused, 4u);
  EXPECT_NE(fuser_->totals().summary().find("1 unknown module"), std::string::npos)
      << fuser_->totals().summary();
}

TEST_F(TactileFuserTest, OnlyTheGroundFacingFlipperSideIsFused) {
  auto map = test::flatGroundMap(params_);
  RobotFrame f;
  f.modules.push_back(test::uniformFrame(params_, "fl_top", 2.0, 100));
  f.modules.push_back(test::uniformFrame(params_, "fl_bottom", 2.0, 100));
  auto st = fuser_->fuse(f, poses_, flippers_still_, *map);
  ASSERT_TRUE(st.isOk()) << st.status().message();
  EXPECT_EQ(st->off_ground, 1u);
  EXPECT_EQ(st->contacts, 16u);
  // fl's bottom pad at angle 0: x = 0.25 + 0.15 +- 0.075, y = 0.29 +- 0.025 around the robot;
  // 0.075 m below base_link, 0.025 m above the ground: it presses on the ground voxels.
  const auto touched = touchedVoxels(*map);
  ASSERT_FALSE(touched.empty());
  for (const auto& [i, j, k] : touched) {
    EXPECT_GE((i + 0.5) * 0.05, kX + 0.325 - 0.05);
    EXPECT_LE((i + 0.5) * 0.05, kX + 0.475 + 0.05);
    EXPECT_GE((j + 0.5) * 0.05, kY + 0.265 - 0.05);
    EXPECT_LE((j + 0.5) * 0.05, kY + 0.315 + 0.05);
    EXPECT_EQ(k, 0);
  }
}

}  // namespace
}  // namespace octotrav::tactile
