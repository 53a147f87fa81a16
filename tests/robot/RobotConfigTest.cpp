#include "octree_trav/robot/RobotConfig.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "RobotTestFiles.h"
#include "octree_trav/robot/RobotDescription.h"

namespace octotrav::robot {
namespace {

namespace fs = std::filesystem;

TEST(RobotConfig, ShippedConfigLoadsAndValidates) {
  auto params = loadRobotConfig(test::shippedYaml());
  ASSERT_TRUE(params.isOk()) << params.status().message();
  EXPECT_TRUE(params->validate().isOk()) << params->validate().message();
  EXPECT_EQ(params->name, "tracked_rescue");
}

TEST(RobotConfig, ShippedConfigHasTheDocumentedValues) {
  auto loaded = loadRobotConfig(test::shippedYaml());
  ASSERT_TRUE(loaded.isOk()) << loaded.status().message();
  const RobotParams& p = loaded.value();
  EXPECT_DOUBLE_EQ(p.resolution_m, 0.05);
  EXPECT_DOUBLE_EQ(p.max_range_m, 30.0);
  EXPECT_DOUBLE_EQ(p.prob_hit, 0.7);
  EXPECT_DOUBLE_EQ(p.prob_miss, 0.45);
  EXPECT_DOUBLE_EQ(p.clamp_min, 0.1192);
  EXPECT_DOUBLE_EQ(p.clamp_max, 0.971);
  EXPECT_DOUBLE_EQ(p.footprint_radius_m, 0.35);
  EXPECT_DOUBLE_EQ(p.clearance_height_m, 0.50);
  EXPECT_DOUBLE_EQ(p.robot_mass_kg, 45.0);
  EXPECT_DOUBLE_EQ(p.step_critical_m, 0.20);
  EXPECT_NEAR(p.slope_critical_rad, 0.5235987756, 1e-9);  // 30 degrees in the YAML
  EXPECT_DOUBLE_EQ(p.roughness_critical_m, 0.05);
  EXPECT_DOUBLE_EQ(p.weight_step, 0.4);
  EXPECT_DOUBLE_EQ(p.weight_slope, 0.4);
  EXPECT_DOUBLE_EQ(p.weight_roughness, 0.2);
  EXPECT_DOUBLE_EQ(p.t_threshold, 0.5);
  EXPECT_DOUBLE_EQ(p.sigma2_threshold, 0.02);
  EXPECT_DOUBLE_EQ(p.m_free, 0.3);
  EXPECT_DOUBLE_EQ(p.m_occ, 0.7);
  EXPECT_DOUBLE_EQ(p.neighbour_band_m, 0.35);
  EXPECT_DOUBLE_EQ(p.support_radius_max_m, 3.2);
  EXPECT_EQ(p.min_support_voxels, 6);
  EXPECT_DOUBLE_EQ(p.prior_variance, 0.1);
  EXPECT_DOUBLE_EQ(p.measurement_variance, 0.02);
  EXPECT_DOUBLE_EQ(p.coverage_variance, 0.2);
  EXPECT_EQ(p.saturation_points, 2);
  EXPECT_DOUBLE_EQ(p.tactile_pressure_threshold_kpa, 2.0);
  EXPECT_DOUBLE_EQ(p.tactile_variance, 0.01);
  EXPECT_DOUBLE_EQ(p.tactile_t, 0.0);

  // Relative paths are resolved against the YAML's folder and stored absolute.
  const fs::path config = fs::path(test::shippedConfigDir());
  EXPECT_TRUE(fs::path(p.urdf_path).is_absolute());
  EXPECT_TRUE(fs::equivalent(p.urdf_path, config / "robots" / "tracked_rescue.urdf"));
  EXPECT_TRUE(fs::path(p.calibration_path).is_absolute());
  EXPECT_TRUE(fs::equivalent(p.calibration_path, config / "calibration" / "chassis_table1.csv"));
}

TEST(RobotConfig, ShippedConfigHasTheNineTactilePads) {
  auto loaded = loadRobotConfig(test::shippedYaml());
  ASSERT_TRUE(loaded.isOk()) << loaded.status().message();
  const auto& modules = loaded->tactile_modules;
  ASSERT_EQ(modules.size(), 9u);
  EXPECT_EQ(modules[0].name, "chassis");
  EXPECT_EQ(modules[0].link, "chassis_pad");
  EXPECT_EQ(modules[0].rows, 15);
  EXPECT_EQ(modules[0].cols, 15);
  EXPECT_DOUBLE_EQ(modules[0].size_x_m, 0.405);
  EXPECT_DOUBLE_EQ(modules[0].size_y_m, 0.305);
  std::vector<std::string> names;
  for (std::size_t i = 1; i < modules.size(); ++i) {
    names.push_back(modules[i].name);
    EXPECT_EQ(modules[i].link, modules[i].name + "_pad");
    EXPECT_EQ(modules[i].rows, 4);
    EXPECT_EQ(modules[i].cols, 4);
    EXPECT_DOUBLE_EQ(modules[i].size_x_m, 0.15);
    EXPECT_DOUBLE_EQ(modules[i].size_y_m, 0.05);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"fl_top", "fl_bottom", "fr_top", "fr_bottom", "bl_top",
                                             "bl_bottom", "br_top", "br_bottom"}));
  for (const auto& m : modules) EXPECT_EQ(m.id.size(), 17u) << m.id;
}

TEST(RobotConfig, DescriptionCarriesTheModelFramesAndFlippers) {
  auto d = loadRobotDescription(test::shippedYaml());
  ASSERT_TRUE(d.isOk()) << d.status().message();
  EXPECT_EQ(d->base_link, "base_link");
  EXPECT_EQ(d->lidar_link, "velodyne");
  ASSERT_TRUE(d->model);
  EXPECT_EQ(d->model->baseLink(), "base_link");
  // The URDF's masses agree with the YAML's.
  EXPECT_NEAR(d->model->totalMassKg(), d->params.robot_mass_kg, 1e-9);
  EXPECT_EQ(d->flipper_joints,
            (std::map<std::string, std::string>{
                {"bl", "bl_joint"}, {"br", "br_joint"}, {"fl", "fl_joint"}, {"fr", "fr_joint"}}));
  for (const auto& m : d->params.tactile_modules) EXPECT_TRUE(d->model->hasLink(m.link));
  EXPECT_TRUE(fs::path(d->yaml_path).is_absolute());
}

TEST(RobotConfig, ShippedCalibrationHasTheShapeOfTableOne) {
  // The tactile layer parses the numbers; here only that the file the YAML names is the table:
  // a header with weight and max/avg per zone, then ten loads from 0 to 10.2 kg.
  auto loaded = loadRobotConfig(test::shippedYaml());
  ASSERT_TRUE(loaded.isOk()) << loaded.status().message();
  std::istringstream csv(test::readText(loaded->calibration_path));
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_EQ(line,
            "weight_g,zone11_max,zone11_avg,zone12_max,zone12_avg,zone21_max,zone21_avg,zone22_max,"
            "zone22_avg");
  std::vector<std::string> weights;
  while (std::getline(csv, line)) {
    if (line.empty()) continue;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 8) << line;
    weights.push_back(line.substr(0, line.find(',')));
  }
  EXPECT_EQ(weights, (std::vector<std::string>{"0", "1300", "2600", "3900", "5200", "6200", "7200",
                                               "8200", "9200", "10200"}));
}

TEST(RobotConfig, OptionalSectionsFallBackToTheCoreDefaults) {
  // Without estimator:, sensor_model:, m_free/m_occ and tactile: the loader keeps the
  // RobotParams defaults.
  test::TempDir dir;
  const std::string yaml =
      "name: small\n"
      "urdf: {file: " +
      test::shippedUrdf() +
      ", base_link: base_link, lidar_link: velodyne}\n"
      "map: {resolution_m: 0.1, max_range_m: 20}\n"
      "body: {footprint_radius_m: 0.3, clearance_height_m: 0.4, mass_kg: 20}\n"
      "traversability:\n"
      "  critical: {step_height_m: 0.1, slope_deg: 20, roughness_m: 0.04}\n"
      "  weights: {step: 0.5, slope: 0.3, roughness: 0.2}\n"
      "thresholds: {t_threshold: 0.6, sigma2_threshold: 0.03}\n";
  auto loaded = loadRobotConfig(dir.write("small.yaml", yaml));
  ASSERT_TRUE(loaded.isOk()) << loaded.status().message();
  const RobotParams defaults;
  EXPECT_EQ(loaded->name, "small");
  EXPECT_DOUBLE_EQ(loaded->resolution_m, 0.1);
  EXPECT_NEAR(loaded->slope_critical_rad, 20.0 * 3.14159265358979323846 / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(loaded->weight_step, 0.5);
  EXPECT_DOUBLE_EQ(loaded->prob_hit, defaults.prob_hit);
  EXPECT_DOUBLE_EQ(loaded->m_free, defaults.m_free);
  EXPECT_EQ(loaded->min_support_voxels, defaults.min_support_voxels);
  EXPECT_DOUBLE_EQ(loaded->prior_variance, defaults.prior_variance);
  EXPECT_TRUE(loaded->tactile_modules.empty());
  EXPECT_TRUE(loaded->calibration_path.empty());
}

}  // namespace
}  // namespace octotrav::robot
