#include "tactile_layer/ContactKinematics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "TactileTestSupport.h"

namespace octotrav::tactile {
namespace {

// A robot with one flipper: fl's axle 0.25 m ahead and 0.29 m left of base_link, turning about
// y; its bottom pad 0.15 m along the flipper and 0.075 m below its axis, rolled by pi so that
// its z axis (the outward normal) points down at angle 0.
constexpr const char* kUrdf = R"(<?xml version="1.0"?>
<robot name="one_flipper">
  <link name="base_link"/>
  <link name="chassis_pad"/>
  <link name="fl"/>
  <link name="fl_bottom_pad"/>
  <link name="fl_top_pad"/>
  <joint name="chassis_pad_joint" type="fixed">
    <parent link="base_link"/><child link="chassis_pad"/>
    <origin xyz="0 0 -0.06" rpy="3.14159265358979 0 0"/>
  </joint>
  <joint name="fl_joint" type="continuous">
    <parent link="base_link"/><child link="fl"/>
    <origin xyz="0.25 0.29 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="fl_bottom_pad_joint" type="fixed">
    <parent link="fl"/><child link="fl_bottom_pad"/>
    <origin xyz="0.15 0 -0.075" rpy="3.14159265358979 0 0"/>
  </joint>
  <joint name="fl_top_pad_joint" type="fixed">
    <parent link="fl"/><child link="fl_top_pad"/>
    <origin xyz="0.15 0 0.075" rpy="0 0 0"/>
  </joint>
</robot>)";

class ContactKinematicsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    RobotParams p;
    p.tactile_modules.push_back({"01", "chassis", "chassis_pad", 15, 15, 0.405, 0.305});
    p.tactile_modules.push_back({"02", "fl_bottom", "fl_bottom_pad", 4, 4, 0.15, 0.05});
    p.tactile_modules.push_back({"03", "fl_top", "fl_top_pad", 4, 4, 0.15, 0.05});
    auto reg = ModuleRegistry::fromParams(p);
    ASSERT_TRUE(reg.isOk()) << reg.status().message();
    registry_ = reg.value();
    auto model = robot::RobotModel::fromUrdfString(kUrdf, "one_flipper");
    ASSERT_TRUE(model.isOk()) << model.status().message();
    auto k = ContactKinematics::create(model.value(), registry_);
    ASSERT_TRUE(k.isOk()) << k.status().message();
    kin_ = std::make_unique<ContactKinematics>(std::move(k.value()));
  }
  Eigen::Vector3d firstContact(double angle_deg) {
    const PadInfo* pad = registry_.findByName("fl_bottom");
    auto p = kin_->contactPointsBase(*pad, {angle_deg * M_PI / 180, 0, 0, 0});
    EXPECT_TRUE(p.isOk()) << p.status().message();
    return p->front();
  }
  ModuleRegistry registry_;
  std::unique_ptr<ContactKinematics> kin_;
};

// Contact point (0, 0) of the 4 x 4 pad over 0.15 m x 0.05 m lies at (-0.05625, -0.01875, 0) in
// the pad frame; the roll by pi puts it at (0.09375, 0.01875, -0.075) in the flipper frame. A
// rotation by a about y maps (x, z) to (x cos a + z sin a, -x sin a + z cos a).
TEST_F(ContactKinematicsTest, FlipperPadPointAtZeroDegrees) {
  const Eigen::Vector3d p = firstContact(0);
  EXPECT_NEAR(p.x(), 0.34375, 1e-9);
  EXPECT_NEAR(p.y(), 0.30875, 1e-9);
  EXPECT_NEAR(p.z(), -0.075, 1e-9);
}

TEST_F(ContactKinematicsTest, FlipperPadPointAtNinetyDegrees) {
  // x' = z = -0.075, z' = -x = -0.09375: the tip turned down.
  const Eigen::Vector3d p = firstContact(90);
  EXPECT_NEAR(p.x(), 0.175, 1e-9);
  EXPECT_NEAR(p.y(), 0.30875, 1e-9);
  EXPECT_NEAR(p.z(), -0.09375, 1e-9);
}

TEST_F(ContactKinematicsTest, FlipperPadPointAtTwoHundredDegrees) {
  // cos 200 = -0.9396926, sin 200 = -0.3420201:
  // x' = -0.9396926 * 0.09375 + -0.3420201 * -0.075 = -0.0624447 -> 0.1875553
  // z' = 0.3420201 * 0.09375 + -0.9396926 * -0.075 = 0.1025413
  const Eigen::Vector3d p = firstContact(200);
  EXPECT_NEAR(p.x(), 0.1875553, 1e-6);
  EXPECT_NEAR(p.y(), 0.30875, 1e-9);
  EXPECT_NEAR(p.z(), 0.1025413, 1e-6);
}

TEST_F(ContactKinematicsTest, ChassisPadLiesUnderTheBase) {
  auto p = kin_->contactPointsBase(*registry_.findByName("chassis"), {0, 0, 0, 0});
  ASSERT_TRUE(p.isOk());
  ASSERT_EQ(p->size(), 225u);
  // Row 0, column 0: (-0.189, -0.14233) in the pad frame; the roll flips y.
  EXPECT_NEAR(p->front().x(), -0.189, 1e-9);
  EXPECT_NEAR(p->front().y(), 0.305 / 2 - 0.305 / 30, 1e-9);
  EXPECT_NEAR(p->front().z(), -0.06, 1e-9);
}

TEST_F(ContactKinematicsTest, GroundFacingSideFollowsTheFlipperAngle) {
  const double d = M_PI / 180;
  EXPECT_EQ(ContactKinematics::groundFacingSide(0), PadSide::kBottom);
  EXPECT_EQ(ContactKinematics::groundFacingSide(45 * d), PadSide::kBottom);
  EXPECT_EQ(ContactKinematics::groundFacingSide(90 * d), PadSide::kBottom);
  EXPECT_EQ(ContactKinematics::groundFacingSide(91 * d), PadSide::kTop);
  EXPECT_EQ(ContactKinematics::groundFacingSide(200 * d), PadSide::kTop);
  EXPECT_EQ(ContactKinematics::groundFacingSide(270 * d), PadSide::kBottom);
  EXPECT_EQ(ContactKinematics::groundFacingSide(300 * d), PadSide::kBottom);
  // The rule agrees with the kinematics: the side whose outward normal (pad z) points down.
  for (double a : {0.0, 60.0, 120.0, 200.0, 250.0, 330.0}) {
    const FlipperAngles angles{a * d, 0, 0, 0};
    const double nz_bottom =
        kin_->padPose(*registry_.findByName("fl_bottom"), angles)->linear()(2, 2);
    const double nz_top = kin_->padPose(*registry_.findByName("fl_top"), angles)->linear()(2, 2);
    const PadSide down = nz_bottom < nz_top ? PadSide::kBottom : PadSide::kTop;
    EXPECT_EQ(ContactKinematics::groundFacingSide(a * d), down) << a;
  }
}

TEST_F(ContactKinematicsTest, RefusesAPadOnALinkTheUrdfDoesNotHave) {
  RobotParams p;
  p.tactile_modules.push_back({"01", "chassis", "belly_pad", 15, 15, 0.405, 0.305});
  auto reg = ModuleRegistry::fromParams(p);
  ASSERT_TRUE(reg.isOk());
  auto model = robot::RobotModel::fromUrdfString(kUrdf, "one_flipper");
  ASSERT_TRUE(model.isOk());
  auto k = ContactKinematics::create(model.value(), *reg);
  ASSERT_FALSE(k.isOk());
  EXPECT_NE(k.status().message().find("belly_pad"), std::string::npos);
}

TEST(ContactKinematicsShipped, EveryShippedPadIsInTheUrdf) {
  const RobotParams p = test::shippedParams();
  auto reg = ModuleRegistry::fromParams(p);
  ASSERT_TRUE(reg.isOk()) << reg.status().message();
  auto k = ContactKinematics::create(test::shippedModel(p), *reg);
  ASSERT_TRUE(k.isOk()) << k.status().message();
  for (const auto& f : flipperNames()) EXPECT_EQ(k->flipperJoint(f), f + "_joint");
}

}  // namespace
}  // namespace octotrav::tactile
