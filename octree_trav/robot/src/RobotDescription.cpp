#include "octree_trav/robot/RobotDescription.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <system_error>

#include "ConfigError.h"
#include "YamlSection.h"

namespace octotrav::robot {

namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kWeightSumTolerance = 1e-6;
constexpr int kMaxContactsPerSide = 1024;

std::string fmt(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

/// "aa:bb:cc:dd:ee:ff", hex digits in either case.
bool isMacAddress(const std::string& s) {
  if (s.size() != 17) return false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i % 3 == 2) {
      if (s[i] != ':') return false;
    } else if (!std::isxdigit(static_cast<unsigned char>(s[i]))) {
      return false;
    }
  }
  return true;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

double positive(YamlSection& s, const std::string& key) {
  const double v = s.requiredDouble(key);
  if (!(v > 0.0)) s.fail(key, "is " + fmt(v) + ": must be > 0");
  return v;
}

double positiveOr(YamlSection& s, const std::string& key, double fallback) {
  if (!s.has(key)) return s.optionalDouble(key, fallback);
  return positive(s, key);
}

double unitInterval(YamlSection& s, const std::string& key) {
  const double v = s.requiredDouble(key);
  if (!(v >= 0.0 && v <= 1.0)) s.fail(key, "is " + fmt(v) + ": must be in [0, 1]");
  return v;
}

/// A path from the YAML, relative to the YAML's folder, made absolute; must be a file.
std::string resolveFile(YamlSection& s, const std::string& key, const fs::path& yaml_dir) {
  const std::string given = s.requiredString(key);
  fs::path p(given);
  if (p.is_relative()) p = yaml_dir / p;
  p = p.lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) {
    throw ConfigError(StatusCode::kNotFound, s.where(key) + ": '" + s.keyPath(key) + "' names '" +
                                                 given + "', but '" + p.string() +
                                                 "' is not a file");
  }
  return p.string();
}

void readMap(YamlSection map, RobotParams& p) {
  p.resolution_m = positive(map, "resolution_m");
  p.max_range_m = positive(map, "max_range_m");
  YamlSection model = map.optionalSection("sensor_model");
  p.prob_hit = model.optionalDouble("prob_hit", p.prob_hit);
  p.prob_miss = model.optionalDouble("prob_miss", p.prob_miss);
  p.clamp_min = model.optionalDouble("clamp_min", p.clamp_min);
  p.clamp_max = model.optionalDouble("clamp_max", p.clamp_max);
  model.finish();
  map.finish();
}

void readBody(YamlSection body, RobotParams& p) {
  p.footprint_radius_m = positive(body, "footprint_radius_m");
  p.clearance_height_m = positive(body, "clearance_height_m");
  p.robot_mass_kg = positive(body, "mass_kg");
  body.finish();
}

void readTraversability(YamlSection trav, RobotParams& p) {
  YamlSection critical = trav.requiredSection("critical");
  p.step_critical_m = positive(critical, "step_height_m");
  const double slope_deg = critical.requiredDouble("slope_deg");
  if (!(slope_deg > 0.0 && slope_deg < 90.0)) {
    critical.fail("slope_deg", "is " + fmt(slope_deg) + ": must be in (0, 90) degrees");
  }
  p.slope_critical_rad = slope_deg * kPi / 180.0;
  p.roughness_critical_m = positive(critical, "roughness_m");
  critical.finish();

  YamlSection weights = trav.requiredSection("weights");
  p.weight_step = unitInterval(weights, "step");
  p.weight_slope = unitInterval(weights, "slope");
  p.weight_roughness = unitInterval(weights, "roughness");
  const double sum = p.weight_step + p.weight_slope + p.weight_roughness;
  if (std::abs(sum - 1.0) > kWeightSumTolerance) {
    throw ConfigError(StatusCode::kInvalidArgument, weights.where() + ": '" + weights.keyPath("") +
                                                        "' step + slope + roughness = " + fmt(sum) +
                                                        ": must sum to 1");
  }
  weights.finish();
  trav.finish();
}

void readThresholds(YamlSection th, RobotParams& p) {
  p.t_threshold = th.requiredDouble("t_threshold");
  if (!(p.t_threshold > 0.0 && p.t_threshold <= 1.0)) {
    th.fail("t_threshold", "is " + fmt(p.t_threshold) + ": must be in (0, 1]");
  }
  p.sigma2_threshold = positive(th, "sigma2_threshold");
  p.m_free = th.optionalDouble("m_free", p.m_free);
  p.m_occ = th.optionalDouble("m_occ", p.m_occ);
  th.finish();
}

void readEstimator(YamlSection est, RobotParams& p) {
  p.neighbour_band_m = positiveOr(est, "neighbour_band_m", p.neighbour_band_m);
  p.support_radius_max_m = positiveOr(est, "support_radius_max_m", p.support_radius_max_m);
  p.min_support_voxels = est.optionalInt("min_support_voxels", p.min_support_voxels);
  p.prior_variance = positiveOr(est, "prior_variance", p.prior_variance);
  p.measurement_variance = positiveOr(est, "measurement_variance", p.measurement_variance);
  p.coverage_variance = est.optionalDouble("coverage_variance", p.coverage_variance);
  p.saturation_points = est.optionalInt("saturation_points", p.saturation_points);
  est.finish();
}

/// Contact points along one side of a pad: bounded so that rows x cols stays a sane frame size.
int readContactCount(YamlSection& m, const std::string& key) {
  const int n = m.requiredInt(key);
  if (n <= 0 || n > kMaxContactsPerSide) {
    m.fail(key, "is " + std::to_string(n) + ": must be in [1, " +
                    std::to_string(kMaxContactsPerSide) + "]");
  }
  return n;
}

TactileModuleParams readModule(YamlSection m) {
  TactileModuleParams module;
  module.id = m.requiredString("id");
  if (!isMacAddress(module.id)) {
    m.fail("id", "is '" + module.id + "': must be a MAC address like 02:0c:7a:00:00:01");
  }
  module.id = lower(module.id);
  module.name = m.requiredString("name");
  module.link = m.requiredString("link");
  module.rows = readContactCount(m, "rows");
  module.cols = readContactCount(m, "cols");
  module.size_x_m = positive(m, "size_x_m");
  module.size_y_m = positive(m, "size_y_m");
  m.finish();
  return module;
}

void readTactile(YamlSection tactile, const fs::path& yaml_dir, RobotParams& p) {
  if (!tactile.present()) return;
  if (tactile.has("calibration"))
    p.calibration_path = resolveFile(tactile, "calibration", yaml_dir);
  p.tactile_pressure_threshold_kpa =
      tactile.optionalDouble("pressure_threshold_kpa", p.tactile_pressure_threshold_kpa);
  if (p.tactile_pressure_threshold_kpa < 0.0) {
    tactile.fail("pressure_threshold_kpa",
                 "is " + fmt(p.tactile_pressure_threshold_kpa) + ": must be >= 0");
  }
  p.tactile_variance = positiveOr(tactile, "variance", p.tactile_variance);
  p.tactile_t = tactile.optionalDouble("touched_t", p.tactile_t);
  if (!(p.tactile_t >= 0.0 && p.tactile_t <= 1.0)) {
    tactile.fail("touched_t", "is " + fmt(p.tactile_t) + ": must be in [0, 1]");
  }
  std::set<std::string> ids;
  std::set<std::string> names;
  for (YamlSection& m : tactile.requiredSectionList("modules")) {
    TactileModuleParams module = readModule(m);
    if (!ids.insert(module.id).second) m.fail("id", "'" + module.id + "' is used twice");
    if (!names.insert(module.name).second) m.fail("name", "'" + module.name + "' is used twice");
    p.tactile_modules.push_back(std::move(module));
  }
  tactile.finish();
}

/// Loads the URDF and checks that it has every link and joint the YAML names.
void readUrdf(YamlSection urdf, const fs::path& yaml_dir, RobotDescription& d,
              const std::vector<std::string>& module_links,
              const std::vector<std::string>& module_keys) {
  d.params.urdf_path = resolveFile(urdf, "file", yaml_dir);
  Result<std::shared_ptr<const RobotModel>> model = RobotModel::fromUrdfFile(d.params.urdf_path);
  if (!model) {
    throw ConfigError(model.status().code(), urdf.where("file") + ": '" + urdf.keyPath("file") +
                                                 "': " + model.status().message());
  }
  d.model = model.value();

  d.base_link = urdf.requiredString("base_link");
  if (d.base_link != d.model->baseLink()) {
    urdf.fail("base_link", "is '" + d.base_link + "', but the root link of '" + d.params.urdf_path +
                               "' is '" + d.model->baseLink() + "'");
  }
  d.lidar_link = urdf.requiredString("lidar_link");
  if (!d.model->hasLink(d.lidar_link)) {
    urdf.fail("lidar_link", "names link '" + d.lidar_link + "', which '" + d.params.urdf_path +
                                "' does not have");
  }
  YamlSection flippers = urdf.optionalSection("flipper_joints");
  static const std::set<std::string> kFlippers = {"fl", "fr", "bl", "br"};
  for (const std::string& flipper : flippers.keys()) {
    if (kFlippers.count(flipper) == 0) {
      throw ConfigError(StatusCode::kInvalidArgument, flippers.where(flipper) + ": unknown key '" +
                                                          flippers.keyPath(flipper) +
                                                          "' (flippers are fl, fr, bl, br)");
    }
    const std::string joint = flippers.requiredString(flipper);
    if (!d.model->isMovableJoint(joint)) {
      flippers.fail(flipper, "names joint '" + joint + "', which is not a movable joint of '" +
                                 d.params.urdf_path + "'");
    }
    d.flipper_joints[flipper] = joint;
  }
  urdf.finish();

  for (std::size_t i = 0; i < module_links.size(); ++i) {
    if (!d.model->hasLink(module_links[i])) {
      throw ConfigError(StatusCode::kInvalidArgument, module_keys[i] + " names link '" +
                                                          module_links[i] + "', which '" +
                                                          d.params.urdf_path + "' does not have");
    }
  }
}

RobotDescription readDescription(const std::string& yaml_path) {
  std::error_code ec;
  if (!fs::is_regular_file(yaml_path, ec)) {
    throw ConfigError(StatusCode::kNotFound,
                      "loadRobotConfig: robot config '" + yaml_path + "' is not a file");
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(StatusCode::kBadFile, yaml_path + ":" + std::to_string(e.mark.line + 1) +
                                                ": not valid YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw ConfigError(StatusCode::kIoError,
                      "loadRobotConfig: cannot read '" + yaml_path + "': " + e.what());
  }
  if (!root.IsDefined() || root.IsNull()) {
    throw ConfigError(StatusCode::kBadFile, yaml_path + ": the robot config is empty");
  }

  RobotDescription d;
  d.yaml_path = fs::absolute(yaml_path).lexically_normal().string();
  const fs::path yaml_dir = fs::path(d.yaml_path).parent_path();
  YamlSection top(root, "", yaml_path);
  d.params.name = top.requiredString("name");
  readMap(top.requiredSection("map"), d.params);
  readBody(top.requiredSection("body"), d.params);
  readTraversability(top.requiredSection("traversability"), d.params);
  readThresholds(top.requiredSection("thresholds"), d.params);
  readEstimator(top.optionalSection("estimator"), d.params);
  readTactile(top.optionalSection("tactile"), yaml_dir, d.params);

  std::vector<std::string> module_links;
  std::vector<std::string> module_keys;
  for (std::size_t i = 0; i < d.params.tactile_modules.size(); ++i) {
    module_links.push_back(d.params.tactile_modules[i].link);
    module_keys.push_back(yaml_path + ": 'tactile.modules[" + std::to_string(i) + "].link' (" +
                          d.params.tactile_modules[i].name + ")");
  }
  readUrdf(top.requiredSection("urdf"), yaml_dir, d, module_links, module_keys);
  top.finish();

  // The core's own range and consistency checks, as a backstop (e.g. m_free < m_occ).
  const Status valid = d.params.validate();
  if (!valid) throw ConfigError(valid.code(), yaml_path + ": " + valid.message());
  return d;
}

}  // namespace

Result<RobotDescription> loadRobotDescription(const std::string& yaml_path) {
  try {
    return readDescription(yaml_path);
  } catch (const ConfigError& e) {
    return e.status();
  } catch (const YAML::Exception& e) {
    // yaml-cpp reports a few structural problems (e.g. a bad node access) by exception.
    return Status::badFile(yaml_path + ": " + e.what());
  }
}

}  // namespace octotrav::robot
