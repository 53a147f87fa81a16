#include "scenarios/TactileSimulator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "octree_trav/TraversabilityMap.h"
#include "octree_trav/robot/RobotConfig.h"
#include "scenarios/SceneLoader.h"
#include "scenarios/TactileScores.h"
#include "tactile_layer/FlipperBuffer.h"
#include "tactile_layer/MonotoneCurve.h"
#include "tactile_layer/PoseBuffer.h"
#include "tactile_layer/TactileFuser.h"

using namespace octotrav;
using namespace octotrav::scenarios;

namespace {

constexpr double kG = 9.80665;
constexpr double kDeg = M_PI / 180.0;

const char* kFloor = R"(
kind: traversable
resolution_m: 0.1
path:
  - {x: -1, y: 0, z: 0, speed: 1.0}
  - {x: 1, y: 0, z: 0}
solids:
  - slab: {x: [-3, 3], y: [-3, 3], top: 0.0, thickness: 0.2}
)";

RobotParams shippedRobot(double mass_kg) {
  auto robot = robot::loadRobotConfig(robot::defaultRobotConfigPath());
  EXPECT_TRUE(robot.isOk()) << robot.status().message();
  RobotParams p = *robot;
  p.robot_mass_kg = mass_kg;
  p.resolution_m = 0.1;
  return p;
}

struct Rig {
  RobotParams params;
  std::shared_ptr<const robot::RobotModel> model;
  Scene scene;
  std::unique_ptr<TactileSimulator> sim;
};

Rig makeRig(double mass_kg) {
  Rig rig;
  rig.params = shippedRobot(mass_kg);
  auto model = robot::RobotModel::fromUrdfFile(rig.params.urdf_path);
  EXPECT_TRUE(model.isOk()) << model.status().message();
  rig.model = *model;
  auto scene = parseScene(kFloor, "floor.yaml");
  EXPECT_TRUE(scene.isOk()) << scene.status().message();
  rig.scene = std::move(*scene);
  auto sim = TactileSimulator::create(rig.params, rig.model, rig.scene.solids);
  EXPECT_TRUE(sim.isOk()) << sim.status().message();
  rig.sim = std::move(*sim);
  return rig;
}

// base_link at height z over the floor (top at 0), level, facing +x.
Eigen::Isometry3d baseAt(double z) { return Eigen::Isometry3d(Eigen::Translation3d(0, 0, z)); }

tactile::FlipperAngles all(double deg) { return {deg * kDeg, deg * kDeg, deg * kDeg, deg * kDeg}; }

int chassisIndex(const TactileSimulator& sim) {
  const auto& pads = sim.registry().pads();
  for (std::size_t k = 0; k < pads.size(); ++k)
    if (pads[k].name == "chassis") return static_cast<int>(k);
  return -1;
}

}  // namespace

TEST(MonotoneCurveInverse, UndoesTheCurveAndClampsAtItsEnds) {
  auto c = tactile::MonotoneCurve::fit({0, 41, 67, 80, 88, 95}, {0, 0.41, 0.83, 1.24, 1.65, 1.97});
  ASSERT_TRUE(c.isOk());
  for (double x = 0.5; x < 95; x += 3.7) EXPECT_NEAR(c->inverse((*c)(x)), x, 1e-6) << x;
  EXPECT_DOUBLE_EQ(c->inverse(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(c->inverse(5.0), 95.0);
}

// The chassis pad pressed 1 cm into flat ground, flippers folded over the body (200 deg: no
// flipper pad reaches the ground): the robot's weight spreads evenly over the pad.
TEST(TactileSimulator, ChassisPadOnFlatGroundCarriesTheWeightAndCalibratesBack) {
  const double mass = 30.0;  // below the pad's saturation when spread over the whole pad
  Rig rig = makeRig(mass);
  const int ci = chassisIndex(*rig.sim);
  ASSERT_GE(ci, 0);
  const tactile::PadInfo& chassis = rig.sim->registry().pads()[static_cast<std::size_t>(ci)];
  // The pad sits 0.06 m under base_link: base_link 0.05 m up puts it 1 cm into the floor.
  SimulatedPress press;
  const tactile::RobotFrame f = rig.sim->frame(baseAt(0.05), all(200), 1.0, &press);
  ASSERT_EQ(f.modules.size(), rig.sim->registry().pads().size());
  EXPECT_EQ(press.cells_in_contact, chassis.geometry.cells());
  EXPECT_EQ(press.pad_cells[static_cast<std::size_t>(ci)], chassis.geometry.cells());
  EXPECT_NEAR(press.total_force_n, mass * kG, 1e-6 * mass * kG);
  EXPECT_EQ(press.saturated_cells, 0);

  const double expected_kpa =
      mass * kG / (chassis.geometry.size_x_m * chassis.geometry.size_y_m) / 1e3;  // 2.38 kPa
  const tactile::ModuleFrame& mf = f.modules[static_cast<std::size_t>(ci)];
  EXPECT_EQ(mf.module_id, chassis.id);
  EXPECT_DOUBLE_EQ(mf.stamp_s, 1.0);
  // Zone 11 (corner cell): Table I reads 98 at 7.2 kg (2.29 kPa) and 101 at 8.2 kg (2.60 kPa).
  EXPECT_GE(mf.raw[0], 98.0);
  EXPECT_LE(mf.raw[0], 101.0);
  for (double raw : mf.raw) EXPECT_EQ(raw, std::round(raw));  // whole ADC counts

  // Through the real calibration the frame reads the weight back, within the rounding to
  // whole counts: each raw value is the count nearest to the pressure (the pressure lies within
  // half a count of it on the cell's curve; near the top one count is up to 0.3 kPa).
  const tactile::PadCalibration& cal = rig.sim->calibration();
  const tactile::PressureMatrix m = cal.calibrate(mf, chassis);
  for (int r = 0; r < chassis.geometry.rows; ++r) {
    for (int c = 0; c < chassis.geometry.cols; ++c) {
      const std::size_t i = static_cast<std::size_t>(r * chassis.geometry.cols + c);
      EXPECT_LE(cal.cellPressureKpa(chassis, r, c, mf.raw[i] - 0.5), expected_kpa) << r << "," << c;
      EXPECT_GE(cal.cellPressureKpa(chassis, r, c, mf.raw[i] + 0.5), expected_kpa) << r << "," << c;
      EXPECT_NEAR(m.pressure_kpa[i], expected_kpa, 0.17) << r << "," << c;
      EXPECT_EQ(m.saturated[i], 0) << r << "," << c;
    }
  }
  EXPECT_NEAR(m.sumForce(), mass * kG, 0.03 * mass * kG) << "calibrated force " << m.sumForce();
  // Nothing else touches.
  for (std::size_t k = 0; k < f.modules.size(); ++k) {
    if (static_cast<int>(k) == ci) continue;
    for (double raw : f.modules[k].raw) EXPECT_EQ(raw, 0.0) << f.modules[k].module_id;
  }
}

TEST(TactileSimulator, BeyondTheResponseTheRawValuesSaturateAndAreFlagged) {
  Rig rig = makeRig(45.0);  // 3.57 kPa over the pad, above Table I's top (3.24 kPa)
  const int ci = chassisIndex(*rig.sim);
  ASSERT_GE(ci, 0);
  const tactile::PadInfo& chassis = rig.sim->registry().pads()[static_cast<std::size_t>(ci)];
  SimulatedPress press;
  const tactile::RobotFrame f = rig.sim->frame(baseAt(0.05), all(200), 2.0, &press);
  EXPECT_EQ(press.saturated_cells, chassis.geometry.cells());
  const tactile::ModuleFrame& mf = f.modules[static_cast<std::size_t>(ci)];
  EXPECT_DOUBLE_EQ(mf.raw[0], 106.0);  // zone 11's top measured value
  const tactile::PressureMatrix m = rig.sim->calibration().calibrate(mf, chassis);
  for (uint8_t s : m.saturated) EXPECT_EQ(s, 1);
}

// Standing on its tracks (base_link 0.10 m over the floor): at 0 deg the flippers are stretched
// out 0.025 m over the floor, at 90 deg their tips point down into it, at 200 deg they are
// folded back over the body. The chassis pad is 0.04 m over flat ground and never touches.
TEST(TactileSimulator, FlipperPadsTouchAtNinetyDegreesOnlyOfZeroNinetyTwoHundred) {
  Rig rig = makeRig(45.0);
  const auto& pads = rig.sim->registry().pads();
  for (double deg : {0.0, 90.0, 200.0}) {
    SimulatedPress press;
    rig.sim->frame(baseAt(0.10), all(deg), 0.0, &press);
    for (std::size_t k = 0; k < pads.size(); ++k) {
      const bool bottom = pads[k].side == tactile::PadSide::kBottom;
      if (deg == 90.0 && bottom) {
        EXPECT_GT(press.pad_cells[k], 0) << pads[k].name << " at " << deg;
      } else if (deg != 90.0) {
        EXPECT_EQ(press.pad_cells[k], 0) << pads[k].name << " at " << deg;
      }
    }
    if (deg == 90.0) {
      EXPECT_NEAR(press.total_force_n, 45.0 * kG, 1e-6 * 45.0 * kG);
    }
  }
}

// The frames take the real path (validation, calibration, kinematics, fuser, applyTouches): on
// a map the LiDAR never saw, the flippers' contacts fill the ground under the robot, on the
// true ground, and one frame makes it known and traversable.
TEST(TactileSimulator, FramesThroughTheFuserFillTheBlindSpotOnTheTrueGround) {
  Rig rig = makeRig(45.0);
  TraversabilityMap map(rig.params);
  auto fuser = tactile::TactileFuser::create(rig.params, rig.model);
  ASSERT_TRUE(fuser.isOk()) << fuser.status().message();
  tactile::PoseBuffer poses;
  tactile::FlipperBuffer flippers;
  const Eigen::Isometry3d T_W_B = baseAt(0.10);
  const tactile::FlipperAngles a = all(20);
  ASSERT_TRUE(poses.add(0.0, T_W_B.translation(), Eigen::Quaterniond::Identity()).isOk());
  ASSERT_TRUE(flippers.add(0.0, a).isOk());
  auto st = (*fuser)->fuse(rig.sim->frame(T_W_B, a, 0.0), poses, flippers, map);
  ASSERT_TRUE(st.isOk()) << st.status().message();
  EXPECT_EQ(st->refused, 0u);
  EXPECT_GT(st->contacts, 0u);
  EXPECT_GT(st->filled, 0u);

  TactileScores s;
  scoreTouchedVoxels(map, *rig.scene.solids, s);
  EXPECT_GT(s.touched_voxels, 0u);
  EXPECT_EQ(s.on_ground_column, s.touched_voxels);
  // Under the front-left flipper's bottom pad (0.36 m ahead, 0.29 m left of base_link).
  const VoxelAnswer under = map.query(0.36, 0.29, 0.0);
  ASSERT_TRUE(under.found);
  EXPECT_TRUE(under.flags & kFlagTouched);
  EXPECT_EQ(under.state, TravState::kTraversable);
}

TEST(TactileSimulator, SceneKeyTurnsThePadsOnWithTheirRateAndFlipperAngles) {
  auto on = parseScene(std::string(kFloor) + "tactile: true\n", "a.yaml");
  ASSERT_TRUE(on.isOk()) << on.status().message();
  EXPECT_TRUE(on->tactile.enabled);
  EXPECT_DOUBLE_EQ(on->tactile.flipper_deg[0], 0.0);
  auto map = parseScene(
      std::string(kFloor) + "tactile: {rate_hz: 20, flipper_deg: [10, 20, 30, 40]}\n", "b.yaml");
  ASSERT_TRUE(map.isOk()) << map.status().message();
  EXPECT_TRUE(map->tactile.enabled);
  EXPECT_DOUBLE_EQ(map->tactile.rate_hz, 20.0);
  EXPECT_DOUBLE_EQ(map->tactile.flipper_deg[3], 40.0);
  auto off = parseScene(kFloor, "c.yaml");
  ASSERT_TRUE(off.isOk());
  EXPECT_FALSE(off->tactile.enabled);
  EXPECT_FALSE(parseScene(std::string(kFloor) + "tactile: [1, 2]\n", "d.yaml").isOk());
  EXPECT_FALSE(parseScene(std::string(kFloor) + "tactile: {rate_hz: -1}\n", "e.yaml").isOk());
}
