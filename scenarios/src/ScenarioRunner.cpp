#include "scenarios/ScenarioRunner.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "octree_trav/robot/RobotModel.h"
#include "scenarios/RobotPoser.h"
#include "scenarios/Vlp16.h"

namespace octotrav::scenarios {

namespace {
double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string percent(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.2f%%", 100.0 * v);
  return b;
}
}  // namespace

Eigen::Isometry3d sensorMount(const Scene& scene, const RobotParams& robot) {
  if (robot.urdf_path.empty()) return scene.sensor_mount;
  auto model = robot::RobotModel::fromUrdfFile(robot.urdf_path);
  if (!model) return scene.sensor_mount;
  const auto& m = **model;
  if (!m.hasLink(scene.sensor_link) || !m.hasLink(scene.footprint_link)) return scene.sensor_mount;
  auto T_B_S = m.linkPose(scene.sensor_link, {});
  auto T_B_F = m.linkPose(scene.footprint_link, {});
  if (!T_B_S || !T_B_F) return scene.sensor_mount;
  return T_B_F->inverse() * (*T_B_S);
}

std::vector<std::string> checkExpectations(const Scene& scene, const std::vector<ScoreSet>& s) {
  std::vector<std::string> miss;
  const Expectations& e = scene.expect;
  const ScoreSet& all = s.front();
  std::ostringstream m;
  if (all.cells == 0) miss.push_back("no cell was scored");
  if (!std::isnan(e.f1_min) && all.f1() < e.f1_min) {
    miss.push_back("F1 " + percent(all.f1()) + " < " + percent(e.f1_min));
  }
  if (!std::isnan(e.coverage_min) && all.coverage() < e.coverage_min) {
    miss.push_back("coverage " + percent(all.coverage()) + " < " + percent(e.coverage_min));
  }
  if (!std::isnan(e.unsafe_rate_max) && all.unsafeRate() > e.unsafe_rate_max) {
    miss.push_back("unsafe rate " + percent(all.unsafeRate()) + " > " + percent(e.unsafe_rate_max));
  }
  if (e.unsafe_cells_max >= 0 && static_cast<long>(all.false_pos) > e.unsafe_cells_max) {
    miss.push_back("unsafe cells " + std::to_string(all.false_pos) + " > " +
                   std::to_string(e.unsafe_cells_max));
  }
  if (!std::isnan(e.mixup_max) && all.mixupRate() > e.mixup_max) {
    miss.push_back("floor mix-up " + percent(all.mixupRate()) + " > " + percent(e.mixup_max));
  }
  if (!std::isnan(e.level_f1_min)) {
    for (std::size_t i = 1; i < s.size(); ++i) {
      if (s[i].cells == 0) {
        miss.push_back("level " + s[i].name + ": no cell was scored");
      } else if (s[i].f1() < e.level_f1_min) {
        miss.push_back("level " + s[i].name + ": F1 " + percent(s[i].f1()) + " < " +
                       percent(e.level_f1_min));
      }
    }
  }
  return miss;
}

Result<ScenarioResult> runScenario(const Scene& scene, const RobotParams& robot,
                                   const RunOptions& options) {
  RobotParams params = robot;
  if (scene.resolution_m > 0) params.resolution_m = scene.resolution_m;
  if (scene.max_range_m > 0) params.max_range_m = scene.max_range_m;
  if (Status st = params.validate(); !st) {
    return Status::invalid("runScenario: " + scene.name + ": " + st.message());
  }

  ScenarioResult r;
  r.name = scene.name;
  r.kind = scene.kind;
  r.resolution_m = params.resolution_m;
  r.map = std::make_unique<TraversabilityMap>(params);
  r.map->setInsertionMode(options.insertion);

  const RobotPoser poser(*scene.solids, scene.path, sensorMount(scene, params));
  Vlp16Config sensor_cfg = scene.sensor;
  Vlp16 sensor(sensor_cfg);
  const double period = 1.0 / sensor_cfg.rate_hz;
  const int total =
      static_cast<int>(std::floor(scene.path.duration() / period + 1e-9)) + 1;  // incl. t = 0
  const int scans = options.max_scans > 0 ? std::min(total, options.max_scans) : total;
  const auto pose_at = [&](double t) { return poser.sensorPose(t); };
  double last_stamp = 0;
  for (int k = 0; k < scans; ++k) {
    const double stamp = k * period;
    auto t0 = std::chrono::steady_clock::now();
    Vlp16Scan scan = sensor.scan(*scene.solids, pose_at, stamp);
    r.seconds_sensor += secondsSince(t0);
    r.rays += scan.rays;
    r.returns += scan.returns;
    const Eigen::Quaterniond q(scan.T_W_S.linear());
    const Eigen::Vector3d p = scan.T_W_S.translation();
    const octomap::pose6d pose(
        octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()),
                         static_cast<float>(p.z())),
        octomath::Quaternion(static_cast<float>(q.w()), static_cast<float>(q.x()),
                             static_cast<float>(q.y()), static_cast<float>(q.z())));
    t0 = std::chrono::steady_clock::now();
    auto ins = r.map->insertScan(scan.points_sensor, pose);
    r.seconds_insert += secondsSince(t0);
    if (!ins) {
      return Status(ins.status().code(), "runScenario: " + scene.name + ": scan " +
                                             std::to_string(k) + ": " + ins.status().message());
    }
    last_stamp = stamp;
    ++r.scans;
    if (options.progress) {
      std::fprintf(stderr, "\r%s: scan %d/%d", scene.name.c_str(), k + 1, scans);
      std::fflush(stderr);
    }
  }
  if (options.progress) std::fprintf(stderr, "\n");

  // Score the band around the part of the path that was driven (all of it without a limit).
  auto t0 = std::chrono::steady_clock::now();
  const double until = scans < total ? last_stamp : scene.path.duration() + 1.0;
  const double radius = scene.score_radius_m;
  r.truth = std::make_unique<GroundTruth>(
      scene, params, r.map->resolution(),
      [&](double x, double y) { return scene.path.distanceTo(x, y, until) <= radius; });
  r.seconds_truth = secondsSince(t0);
  t0 = std::chrono::steady_clock::now();
  r.scores = scoreMap(*r.map, *r.truth, scene);
  r.seconds_score = secondsSince(t0);
  r.failures = checkExpectations(scene, r.scores);
  return r;
}

}  // namespace octotrav::scenarios
