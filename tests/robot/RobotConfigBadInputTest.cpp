#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "RobotTestFiles.h"
#include "octree_trav/robot/RobotConfig.h"

namespace octotrav::robot {
namespace {

/// One way to break the shipped YAML: replace `from` (which must occur in it) by `to`; the
/// loader must refuse the result with `code` and a message holding every `expected` piece.
struct BadInput {
  const char* name;
  const char* from;
  const char* to;
  StatusCode code;
  std::vector<std::string> expected;
  bool names_line = false;  ///< the message gives the line of `to`
};

std::ostream& operator<<(std::ostream& os, const BadInput& c) { return os << c.name; }

/// The shipped YAML with its URDF and calibration paths made absolute, so that the variant
/// can be written anywhere.
std::string shippedYamlWithAbsolutePaths() {
  std::string text = test::readText(test::shippedYaml());
  auto replace = [&text](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  };
  replace("file: tracked_rescue.urdf", "file: " + test::shippedUrdf());
  replace("calibration: ../calibration/chassis_table1.csv",
          "calibration: " + test::shippedConfigDir() + "/calibration/chassis_table1.csv");
  return text;
}

class RobotConfigBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(RobotConfigBadInput, IsRefusedWithAMessageNamingTheProblem) {
  const BadInput& c = GetParam();
  std::string text = shippedYamlWithAbsolutePaths();
  const auto at = text.find(c.from);
  ASSERT_NE(at, std::string::npos) << "the shipped YAML no longer holds '" << c.from << "'";
  text.replace(at, std::string(c.from).size(), c.to);
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));

  test::TempDir dir;
  const std::string yaml = dir.write("robot.yaml", text);
  auto loaded = loadRobotConfig(yaml);
  ASSERT_FALSE(loaded.isOk()) << c.name << " was accepted";
  const std::string& message = loaded.status().message();
  EXPECT_EQ(loaded.status().code(), c.code) << message;
  EXPECT_NE(message.find(yaml), std::string::npos) << "no file name in: " << message;
  for (const std::string& piece : c.expected) {
    EXPECT_NE(message.find(piece), std::string::npos) << "'" << piece << "' not in: " << message;
  }
  if (c.names_line) {
    EXPECT_NE(message.find(yaml + ":" + std::to_string(line) + ":"), std::string::npos)
        << "line " << line << " not in: " << message;
  }
}

const StatusCode kInvalid = StatusCode::kInvalidArgument;

INSTANTIATE_TEST_SUITE_P(
    Shipped, RobotConfigBadInput,
    ::testing::Values(
        BadInput{"missing_required_key",
                 "  footprint_radius_m: 0.35\n",
                 "",
                 kInvalid,
                 {"missing required key 'body.footprint_radius_m'"}},
        BadInput{"missing_section",
                 "thresholds:",
                 "thresholdz:",
                 kInvalid,
                 {"missing required key 'thresholds'"}},
        BadInput{"number_of_wrong_type",
                 "resolution_m: 0.05",
                 "resolution_m: fine",
                 kInvalid,
                 {"'map.resolution_m' must be a number, got 'fine'"},
                 true},
        BadInput{"integer_of_wrong_type",
                 "rows: 15,",
                 "rows: 15.5,",
                 kInvalid,
                 {"'tactile.modules[0].rows' must be a whole number, got '15.5'"}},
        BadInput{"section_of_wrong_type",
                 "  weights:                     # must sum to 1\n"
                 "    step: 0.4\n    slope: 0.4\n    roughness: 0.2\n",
                 "  weights: [0.4, 0.4, 0.2]\n",
                 kInvalid,
                 {"'traversability.weights' must be a mapping of keys, got a list"}},
        BadInput{"list_where_a_value_belongs",
                 "mass_kg: 45.0",
                 "mass_kg: [45.0]",
                 kInvalid,
                 {"'body.mass_kg' must be a single value, got a list"}},
        BadInput{"weights_not_summing_to_one",
                 "    roughness: 0.2",
                 "    roughness: 0.3",
                 kInvalid,
                 {"'traversability.weights'", "= 1.1", "must sum to 1"}},
        BadInput{"weight_out_of_range",
                 "    step: 0.4",
                 "    step: -0.4",
                 kInvalid,
                 {"'traversability.weights.step' is -0.4: must be in [0, 1]"}},
        BadInput{"negative_radius",
                 "footprint_radius_m: 0.35",
                 "footprint_radius_m: -0.35",
                 kInvalid,
                 {"'body.footprint_radius_m' is -0.35: must be > 0"},
                 true},
        BadInput{"not_a_finite_number",
                 "max_range_m: 30.0",
                 "max_range_m: .inf",
                 kInvalid,
                 {"'map.max_range_m' must be a finite number"}},
        BadInput{"slope_beyond_ninety_degrees",
                 "slope_deg: 30.0",
                 "slope_deg: 95",
                 kInvalid,
                 {"'traversability.critical.slope_deg' is 95: must be in (0, 90) degrees"}},
        BadInput{"unknown_key_typo",
                 "  clearance_height_m: 0.50\n",
                 "  clearance_height_m: 0.50\n  clearence_height_m: 0.5\n",
                 kInvalid,
                 {"unknown key 'body.clearence_height_m'", "known keys here:"}},
        BadInput{"unknown_top_level_key",
                 "name: tracked_rescue\n",
                 "name: tracked_rescue\ncolour: orange\n",
                 kInvalid,
                 {"unknown key 'colour'"}},
        BadInput{"unknown_module_key",
                 "size_y_m: 0.305}",
                 "size_y_m: 0.305, size_z_m: 0.01}",
                 kInvalid,
                 {"unknown key 'tactile.modules[0].size_z_m'"}},
        BadInput{"unknown_flipper",
                 "br: br_joint}",
                 "br: br_joint, bm: bl_joint}",
                 kInvalid,
                 {"unknown key 'urdf.flipper_joints.bm'"}},
        BadInput{"module_id_not_a_mac",
                 "id: \"02:0c:7a:00:00:01\"",
                 "id: chassis-1",
                 kInvalid,
                 {"'tactile.modules[0].id' is 'chassis-1': must be a MAC address"}},
        BadInput{"module_id_twice",
                 "id: \"02:0c:7a:00:01:02\"",
                 "id: \"02:0c:7a:00:01:01\"",
                 kInvalid,
                 {"'tactile.modules[2].id'", "'02:0c:7a:00:01:01' is used twice"}},
        BadInput{"zero_rows",
                 "rows: 4,  cols: 4,  size_x_m: 0.15,  size_y_m: 0.05}\n    - {id: "
                 "\"02:0c:7a:00:01:02\"",
                 "rows: 0,  cols: 4,  size_x_m: 0.15,  size_y_m: 0.05}\n    - {id: "
                 "\"02:0c:7a:00:01:02\"",
                 kInvalid,
                 {"'tactile.modules[1].rows' is 0: must be in [1, 1024]"}},
        BadInput{"too_many_columns",
                 "cols: 15,",
                 "cols: 100000,",
                 kInvalid,
                 {"'tactile.modules[0].cols' is 100000: must be in [1, 1024]"}},
        BadInput{"key_given_twice",
                 "  mass_kg: 45.0\n",
                 "  mass_kg: 45.0\n  mass_kg: 4.5\n",
                 kInvalid,
                 {"key 'body.mass_kg' is given twice"}},
        BadInput{"lidar_link_not_in_urdf",
                 "lidar_link: velodyne",
                 "lidar_link: ouster",
                 kInvalid,
                 {"'urdf.lidar_link'", "'ouster'", "tracked_rescue.urdf"}},
        BadInput{"pad_link_not_in_urdf",
                 "link: fl_top_pad,",
                 "link: fl_topp_pad,",
                 kInvalid,
                 {"'tactile.modules[1].link'", "'fl_topp_pad'", "tracked_rescue.urdf"}},
        BadInput{"base_link_not_the_root",
                 "base_link: base_link",
                 "base_link: velodyne",
                 kInvalid,
                 {"'urdf.base_link' is 'velodyne'", "root link", "'base_link'"}},
        BadInput{"flipper_joint_fixed",
                 "fl: fl_joint",
                 "fl: velodyne_joint",
                 kInvalid,
                 {"'urdf.flipper_joints.fl'", "'velodyne_joint'", "not a movable joint"}},
        BadInput{"urdf_missing",
                 "tracked_rescue.urdf\n",
                 "no_such_robot.urdf\n",
                 StatusCode::kNotFound,
                 {"'urdf.file'", "no_such_robot.urdf", "is not a file"}},
        BadInput{"calibration_missing",
                 "chassis_table1.csv",
                 "chassis_table9.csv",
                 StatusCode::kNotFound,
                 {"'tactile.calibration'", "chassis_table9.csv"}},
        BadInput{"core_validation_backstop",
                 "  m_free: 0.3",
                 "  m_free: 0.8",
                 kInvalid,
                 {"RobotParams: 'm_free' is 0.8", "m_free < m_occ"}},
        BadInput{"step_above_clearance",
                 "step_height_m: 0.20",
                 "step_height_m: 0.60",
                 kInvalid,
                 {"'step_critical_m' is 0.6", "below clearance_height_m"}},
        BadInput{"yaml_syntax_error",
                 "  resolution_m: 0.05\n",
                 "  resolution_m: [0.05\n",
                 StatusCode::kBadFile,
                 {"not valid YAML"}},
        BadInput{"empty_value",
                 "  t_threshold: 0.5",
                 "  t_threshold:",
                 kInvalid,
                 {"'thresholds.t_threshold' must be a single value, got no value"}}),
    [](const ::testing::TestParamInfo<BadInput>& info) { return std::string(info.param.name); });

TEST(RobotConfigBadFile, MissingYamlIsNotFound) {
  test::TempDir dir;
  const std::string path = (dir.path() / "absent.yaml").string();
  auto loaded = loadRobotConfig(path);
  ASSERT_FALSE(loaded.isOk());
  EXPECT_EQ(loaded.status().code(), StatusCode::kNotFound);
  EXPECT_NE(loaded.status().message().find(path), std::string::npos);
}

TEST(RobotConfigBadFile, EmptyAndNonMappingDocumentsAreRefused) {
  test::TempDir dir;
  auto empty = loadRobotConfig(dir.write("empty.yaml", "# nothing here\n"));
  ASSERT_FALSE(empty.isOk());
  EXPECT_NE(empty.status().message().find("is empty"), std::string::npos);

  auto list = loadRobotConfig(dir.write("list.yaml", "- a\n- b\n"));
  ASSERT_FALSE(list.isOk());
  EXPECT_NE(list.status().message().find("must be a mapping"), std::string::npos)
      << list.status().message();
}

TEST(RobotConfigBadFile, BrokenUrdfIsRefusedWithTheParserReason) {
  test::TempDir dir;
  const std::string urdf =
      dir.write("broken.urdf", "<robot name=\"b\"><link name=\"a\"/><link name=\"a\"/></robot>");
  std::string text = shippedYamlWithAbsolutePaths();
  const std::string from = "file: " + test::shippedUrdf();
  text.replace(text.find(from), from.size(), "file: broken.urdf");
  auto loaded = loadRobotConfig(dir.write("robot.yaml", text));
  ASSERT_FALSE(loaded.isOk());
  EXPECT_EQ(loaded.status().code(), StatusCode::kBadFile);
  EXPECT_NE(loaded.status().message().find("'urdf.file'"), std::string::npos)
      << loaded.status().message();
  EXPECT_NE(loaded.status().message().find("does not parse"), std::string::npos)
      << loaded.status().message();
}

}  // namespace
}  // namespace octotrav::robot
