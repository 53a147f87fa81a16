#include "octree_trav/robot/RobotModel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "RobotTestFiles.h"

namespace octotrav::robot {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kTol = 1e-9;

std::shared_ptr<const RobotModel> shippedModel() {
  auto model = RobotModel::fromUrdfFile(test::shippedUrdf());
  EXPECT_TRUE(model.isOk()) << model.status().message();
  return model.isOk() ? model.value() : nullptr;
}

void expectNear(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected) {
  EXPECT_NEAR(actual.x(), expected.x(), kTol) << actual.transpose();
  EXPECT_NEAR(actual.y(), expected.y(), kTol) << actual.transpose();
  EXPECT_NEAR(actual.z(), expected.z(), kTol) << actual.transpose();
}

TEST(RobotModel, ShippedUrdfHasTheFramesTheDesignNames) {
  auto model = shippedModel();
  ASSERT_TRUE(model);
  EXPECT_EQ(model->name(), "tracked_rescue");
  EXPECT_EQ(model->baseLink(), "base_link");
  for (const char* link : {"base_link", "base_footprint", "velodyne", "chassis_pad", "fl", "fr",
                           "bl", "br", "fl_top_pad", "fl_bottom_pad", "fr_top_pad", "fr_bottom_pad",
                           "bl_top_pad", "bl_bottom_pad", "br_top_pad", "br_bottom_pad"}) {
    EXPECT_TRUE(model->hasLink(link)) << link;
  }
  EXPECT_EQ(model->links().size(), 16u);
  EXPECT_EQ(model->movableJoints(),
            (std::vector<std::string>{"bl_joint", "br_joint", "fl_joint", "fr_joint"}));
  EXPECT_NEAR(model->totalMassKg(), 45.0, 1e-9);
}

TEST(RobotModel, FixedFramesStandWhereTheUrdfPutsThem) {
  auto model = shippedModel();
  ASSERT_TRUE(model);
  auto lidar = model->linkPose("velodyne", {});
  ASSERT_TRUE(lidar.isOk()) << lidar.status().message();
  expectNear(lidar->translation(), {0.10, 0.0, 0.35});
  auto ground = model->linkPose("base_footprint", {});
  ASSERT_TRUE(ground.isOk());
  // VLP-16 optical centre 0.45 m above flat ground.
  EXPECT_NEAR(lidar->translation().z() - ground->translation().z(), 0.45, kTol);

  auto chassis = model->linkPose("chassis_pad", {});
  ASSERT_TRUE(chassis.isOk());
  expectNear(chassis->translation(), {0.0, 0.0, -0.06});
  // Rolled by pi: the pad's x stays forward, its normal z points down.
  expectNear(chassis->linear().col(0), {1.0, 0.0, 0.0});
  expectNear(chassis->linear().col(2), {0.0, 0.0, -1.0});

  auto base = model->linkPose("base_link", {});
  ASSERT_TRUE(base.isOk());
  EXPECT_TRUE(base->isApprox(Eigen::Isometry3d::Identity()));
}

// Front-left bottom pad: axle at (0.25, 0.29, 0) in B, pad centre at (0.15, 0, -0.075) in the
// flipper frame F, rotation R_y(q) about the axle. By hand:
//   p_B = axle + (0.15 cos q - 0.075 sin q, 0, -0.15 sin q - 0.075 cos q)
//   q =   0 deg: (0.40, 0.29, -0.075)     flipper stretched forward, pad facing down
//   q =  90 deg: (0.175, 0.29, -0.15)     flipper pointing down, pad facing back
//   q = 200 deg: (0.1346976, 0.29, 0.1217800)  flipper folded back over the body, 20 deg up
TEST(RobotModel, FrontLeftBottomPadAtFlipperAnglesZeroNinetyTwoHundred) {
  auto model = shippedModel();
  ASSERT_TRUE(model);
  struct Case {
    double deg;
    Eigen::Vector3d position;
    Eigen::Vector3d normal;  // pad z axis in B
  };
  const Case cases[] = {
      {0.0, {0.40, 0.29, -0.075}, {0.0, 0.0, -1.0}},
      {90.0, {0.175, 0.29, -0.15}, {-1.0, 0.0, 0.0}},
      {200.0, {0.1346976176, 0.29, 0.1217799681}, {0.3420201433, 0.0, 0.9396926208}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.deg);
    auto pose = model->linkPose("fl_bottom_pad", {{"fl_joint", c.deg * kDeg}});
    ASSERT_TRUE(pose.isOk()) << pose.status().message();
    EXPECT_NEAR(pose->translation().x(), c.position.x(), 1e-8);
    EXPECT_NEAR(pose->translation().y(), c.position.y(), 1e-8);
    EXPECT_NEAR(pose->translation().z(), c.position.z(), 1e-8);
    EXPECT_NEAR(pose->linear().col(2).x(), c.normal.x(), 1e-8);
    EXPECT_NEAR(pose->linear().col(2).y(), c.normal.y(), 1e-8);
    EXPECT_NEAR(pose->linear().col(2).z(), c.normal.z(), 1e-8);
  }
}

// Rear-left top pad: axle at (-0.25, 0.29, 0), flipper yawed by pi so that x points back,
// pad at (0.15, 0, 0.075) in F. A positive angle turns the rear tip down as well.
TEST(RobotModel, RearFlipperTurnsItsTipDownForPositiveAngles) {
  auto model = shippedModel();
  ASSERT_TRUE(model);
  auto at0 = model->linkPose("bl_top_pad", {{"bl_joint", 0.0}});
  ASSERT_TRUE(at0.isOk());
  expectNear(at0->translation(), {-0.40, 0.29, 0.075});
  expectNear(at0->linear().col(2), {0.0, 0.0, 1.0});
  auto at90 = model->linkPose("bl_top_pad", {{"bl_joint", 90.0 * kDeg}});
  ASSERT_TRUE(at90.isOk());
  expectNear(at90->translation(), {-0.325, 0.29, -0.15});
  expectNear(at90->linear().col(2), {-1.0, 0.0, 0.0});
  // The other flippers' joints do not move this pad.
  auto others = model->linkPose("bl_top_pad", {{"fl_joint", 1.0}, {"br_joint", 2.0}});
  ASSERT_TRUE(others.isOk());
  EXPECT_TRUE(others->isApprox(at0.value(), 1e-12));
}

// The convention docs/robot.md gives and the tactile layer relies on: for every flipper the
// bottom pad faces the ground while cos(q) > 0, the top pad while cos(q) < 0; the left and right
// flippers mirror each other in y, the front and rear ones in x.
TEST(RobotModel, FlipperPadsFaceTheGroundAsTheAngleConventionSays) {
  auto model = shippedModel();
  ASSERT_TRUE(model);
  for (int deg = 0; deg < 360; deg += 5) {
    const double q = deg * kDeg;
    for (const std::string f : {"fl", "fr", "bl", "br"}) {
      SCOPED_TRACE(f + " at " + std::to_string(deg));
      auto top = model->linkPose(f + "_top_pad", {{f + "_joint", q}});
      auto bottom = model->linkPose(f + "_bottom_pad", {{f + "_joint", q}});
      ASSERT_TRUE(top.isOk() && bottom.isOk());
      EXPECT_NEAR(top->linear().col(2).z(), std::cos(q), 1e-12);
      EXPECT_NEAR(bottom->linear().col(2).z(), -std::cos(q), 1e-12);
      // Both pads 0.15 m out along the flipper, 0.075 m off its centre line.
      const double out = f[0] == 'f' ? 1.0 : -1.0;
      const double side = f[1] == 'l' ? 0.29 : -0.29;
      expectNear(bottom->translation(), {out * (0.25 + 0.15 * std::cos(q) - 0.075 * std::sin(q)),
                                         side, -0.15 * std::sin(q) - 0.075 * std::cos(q)});
      expectNear(top->translation(), {out * (0.25 + 0.15 * std::cos(q) + 0.075 * std::sin(q)), side,
                                      -0.15 * std::sin(q) + 0.075 * std::cos(q)});
    }
  }
}

TEST(RobotModel, ContinuousJointTakesAnyTurn) {
  auto model = shippedModel();
  ASSERT_TRUE(model);
  auto a = model->linkPose("fr_top_pad", {{"fr_joint", 200.0 * kDeg}});
  auto b = model->linkPose("fr_top_pad", {{"fr_joint", -160.0 * kDeg}});
  auto c = model->linkPose("fr_top_pad", {{"fr_joint", 560.0 * kDeg}});
  ASSERT_TRUE(a.isOk() && b.isOk() && c.isOk());
  EXPECT_TRUE(a->isApprox(b.value(), 1e-9));
  EXPECT_TRUE(a->isApprox(c.value(), 1e-9));
}

TEST(RobotModel, RefusesUnknownLinkAndBadPositions) {
  auto model = shippedModel();
  ASSERT_TRUE(model);
  auto unknown = model->linkPose("fl_side_pad", {});
  ASSERT_FALSE(unknown.isOk());
  EXPECT_EQ(unknown.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(unknown.status().message().find("unknown link 'fl_side_pad'"), std::string::npos)
      << unknown.status().message();

  auto nan = model->linkPose("fl_top_pad", {{"fl_joint", std::nan("")}});
  ASSERT_FALSE(nan.isOk());
  EXPECT_NE(nan.status().message().find("'fl_joint'"), std::string::npos);
  EXPECT_NE(nan.status().message().find("finite"), std::string::npos);

  auto inf = model->linkPose("fl_top_pad", {{"fl_joint", std::numeric_limits<double>::infinity()}});
  EXPECT_FALSE(inf.isOk());

  auto typo = model->linkPose("fl_top_pad", {{"fl_jiont", 0.5}});
  ASSERT_FALSE(typo.isOk());
  EXPECT_NE(typo.status().message().find("unknown joint 'fl_jiont'"), std::string::npos);

  auto fixed = model->linkPose("fl_top_pad", {{"velodyne_joint", 0.5}});
  ASSERT_FALSE(fixed.isOk());
  EXPECT_NE(fixed.status().message().find("is fixed"), std::string::npos);
}

std::string armUrdf(const std::string& joint_type, const std::string& limit) {
  return "<?xml version=\"1.0\"?><robot name=\"arm\">"
         "<link name=\"root\"/><link name=\"arm\"/><link name=\"tip\"/>"
         "<joint name=\"j\" type=\"" +
         joint_type +
         "\"><parent link=\"root\"/><child link=\"arm\"/>"
         "<origin xyz=\"1 0 0\" rpy=\"0 0 0\"/><axis xyz=\"0 0 2\"/>" +
         limit +
         "</joint>"
         "<joint name=\"t\" type=\"fixed\"><parent link=\"arm\"/><child link=\"tip\"/>"
         "<origin xyz=\"1 0 0\" rpy=\"0 0 0\"/></joint></robot>";
}

TEST(RobotModel, RevoluteJointWithinLimitsOnly) {
  auto model = RobotModel::fromUrdfString(
      armUrdf("revolute", "<limit lower=\"0\" upper=\"1.0\" effort=\"1\" velocity=\"1\"/>"),
      "arm.urdf");
  ASSERT_TRUE(model.isOk()) << model.status().message();
  auto inside = model.value()->linkPose("tip", {{"j", 0.5 * 3.14159265358979323846}});
  ASSERT_FALSE(inside.isOk());  // 90 deg is beyond the 1 rad limit
  EXPECT_EQ(inside.status().code(), StatusCode::kOutOfRange);
  EXPECT_NE(inside.status().message().find("outside its limits"), std::string::npos);

  auto ok = model.value()->linkPose("tip", {{"j", 1.0}});
  ASSERT_TRUE(ok.isOk()) << ok.status().message();
  // The axis (0 0 2) is normalised: rotation of 1 rad about z, then 1 m along the new x.
  expectNear(ok->translation(), {1.0 + std::cos(1.0), std::sin(1.0), 0.0});
}

TEST(RobotModel, FullTurnRevoluteWrapsIntoItsRange) {
  auto model = RobotModel::fromUrdfString(
      armUrdf("revolute",
              "<limit lower=\"0\" upper=\"6.283185307179586\" effort=\"1\" velocity=\"1\"/>"),
      "arm.urdf");
  ASSERT_TRUE(model.isOk()) << model.status().message();
  auto neg = model.value()->linkPose("tip", {{"j", -0.5}});
  auto pos = model.value()->linkPose("tip", {{"j", 6.283185307179586 - 0.5}});
  ASSERT_TRUE(neg.isOk() && pos.isOk()) << neg.status().message();
  EXPECT_TRUE(neg->isApprox(pos.value(), 1e-12));
  expectNear(neg->translation(), {1.0 + std::cos(-0.5), std::sin(-0.5), 0.0});
}

TEST(RobotModel, PrismaticJointSlides) {
  auto model = RobotModel::fromUrdfString(
      armUrdf("prismatic", "<limit lower=\"0\" upper=\"0.3\" effort=\"1\" velocity=\"1\"/>"),
      "arm.urdf");
  ASSERT_TRUE(model.isOk()) << model.status().message();
  auto pose = model.value()->linkPose("tip", {{"j", 0.25}});
  ASSERT_TRUE(pose.isOk());
  expectNear(pose->translation(), {2.0, 0.0, 0.25});
}

TEST(RobotModel, RefusesFloatingJoint) {
  auto model = RobotModel::fromUrdfString(armUrdf("floating", ""), "arm.urdf");
  ASSERT_FALSE(model.isOk());
  EXPECT_EQ(model.status().code(), StatusCode::kBadFile);
  EXPECT_NE(model.status().message().find("floating or planar"), std::string::npos);
}

TEST(RobotModel, MalformedUrdfIsRefusedWithTheParserReason) {
  // A joint whose child link does not exist.
  const std::string xml =
      "<robot name=\"broken\"><link name=\"a\"/>"
      "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"ghost\"/></joint>"
      "</robot>";
  auto model = RobotModel::fromUrdfString(xml, "broken.urdf");
  ASSERT_FALSE(model.isOk());
  EXPECT_EQ(model.status().code(), StatusCode::kBadFile);
  EXPECT_NE(model.status().message().find("'broken.urdf' does not parse"), std::string::npos)
      << model.status().message();
  EXPECT_NE(model.status().message().find("ghost"), std::string::npos) << model.status().message();

  auto not_xml = RobotModel::fromUrdfString("this is not xml", "text.urdf");
  ASSERT_FALSE(not_xml.isOk());
  EXPECT_EQ(not_xml.status().code(), StatusCode::kBadFile);
}

TEST(RobotModel, MissingFileIsNotFound) {
  test::TempDir dir;
  auto model = RobotModel::fromUrdfFile((dir.path() / "absent.urdf").string());
  ASSERT_FALSE(model.isOk());
  EXPECT_EQ(model.status().code(), StatusCode::kNotFound);
  EXPECT_NE(model.status().message().find("absent.urdf"), std::string::npos);
}

}  // namespace
}  // namespace octotrav::robot
