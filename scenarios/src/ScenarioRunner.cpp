#include "scenarios/ScenarioRunner.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "octree_trav/robot/RobotModel.h"
#include "scenarios/RobotPoser.h"
#include "scenarios/TactileSimulator.h"
#include "scenarios/TruthObserver.h"
#include "scenarios/Vlp16.h"
#include "tactile_layer/FlipperBuffer.h"
#include "tactile_layer/PoseBuffer.h"
#include "tactile_layer/TactileFuser.h"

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

std::vector<std::string> checkExpectations(const Scene& scene, const std::vector<ScoreSet>& s,
                                           const std::array<ScoreSet, kSurfaceKinds>& kinds) {
  std::vector<std::string> miss;
  const Expectations& e = scene.expect;
  const ScoreSet& all = s.front();
  if (all.cells == 0) miss.push_back("cells: no cell was scored");
  if (!std::isnan(e.f1_min) && all.f1() < e.f1_min) {
    miss.push_back("f1: F1 " + percent(all.f1()) + " < " + percent(e.f1_min));
  }
  if (!std::isnan(e.coverage_min) && all.coverage() < e.coverage_min) {
    miss.push_back("coverage: coverage " + percent(all.coverage()) + " < " +
                   percent(e.coverage_min));
  }
  if (!std::isnan(e.unsafe_rate_max) && all.unsafeRate() > e.unsafe_rate_max) {
    miss.push_back("unsafe_rate: unsafe rate " + percent(all.unsafeRate()) + " > " +
                   percent(e.unsafe_rate_max));
  }
  if (e.unsafe_cells_max >= 0 && static_cast<long>(all.false_pos) > e.unsafe_cells_max) {
    miss.push_back("unsafe_cells: unsafe cells " + std::to_string(all.false_pos) + " > " +
                   std::to_string(e.unsafe_cells_max));
  }
  if (!std::isnan(e.unsafe_share_max) && all.unsafeShareOfHazards() > e.unsafe_share_max) {
    miss.push_back("unsafe_share: unsafe " + std::to_string(all.false_pos) + " of " +
                   std::to_string(all.hazards) + " hazard cells, " +
                   percent(all.unsafeShareOfHazards()) + " > " + percent(e.unsafe_share_max));
  }
  if (!std::isnan(e.hazard_recall_min) && all.hazardRecall() < e.hazard_recall_min) {
    miss.push_back("hazard_recall: hazard recall " + percent(all.hazardRecall()) + " < " +
                   percent(e.hazard_recall_min) + " (" + std::to_string(all.hazards_found) +
                   " of " + std::to_string(all.hazards_observed) +
                   " observed hazards answered non_traversable, " +
                   std::to_string(all.hazards_unknown) + " unknown)");
  }
  if (!std::isnan(e.mixup_max) && all.mixupRate() > e.mixup_max) {
    miss.push_back("mixup: floor mix-up " + percent(all.mixupRate()) + " > " +
                   percent(e.mixup_max));
  }
  if (!std::isnan(e.level_f1_min)) {
    for (std::size_t i = 1; i < s.size(); ++i) {
      if (s[i].cells == 0) {
        miss.push_back("level_f1:" + s[i].name + ": level " + s[i].name + ": no cell was scored");
      } else if (s[i].f1() < e.level_f1_min) {
        miss.push_back("level_f1:" + s[i].name + ": level " + s[i].name + ": F1 " +
                       percent(s[i].f1()) + " < " + percent(e.level_f1_min));
      }
    }
  }
  for (SurfaceKind k : kAllSurfaceKinds) {
    const double min = e.kind_f1_min[static_cast<int>(k)];
    if (std::isnan(min)) continue;
    const ScoreSet& ks = kinds[static_cast<int>(k)];
    const std::string id = std::string("f1:") + toString(k);
    if (ks.observed == 0) {
      miss.push_back(id + ": no observed " + toString(k) + " cell was scored");
    } else if (kindF1(ks, k) < min) {
      miss.push_back(id + ": " + toString(k) + " F1 " + percent(kindF1(ks, k)) + " < " +
                     percent(min));
    }
  }
  return miss;
}

std::string missedCheck(const std::string& miss) { return miss.substr(0, miss.find(": ")); }

std::vector<std::string> checkTactile(const TactileScores& t) {
  std::vector<std::string> miss;
  if (!t.enabled) return miss;
  if (t.touched_voxels == 0) {
    miss.push_back("tactile: no voxel was touched");
  } else if (t.on_ground < t.touched_voxels) {
    miss.push_back("tactile: " + std::to_string(t.touched_voxels - t.on_ground) + " of " +
                   std::to_string(t.touched_voxels) + " touched voxels off the true ground");
  }
  return miss;
}

namespace {

// The simulated pads of a run: frames at the tactile rate, through the real fusion path.
class TactilePath {
 public:
  static Result<std::unique_ptr<TactilePath>> create(const Scene& scene,
                                                     const RobotParams& params) {
    if (params.urdf_path.empty()) return Status::invalid("tactile: the robot config names no URDF");
    auto model = robot::RobotModel::fromUrdfFile(params.urdf_path);
    if (!model) return model.status();
    auto T_B_F = (*model)->linkPose(scene.footprint_link, {});
    if (!T_B_F) return T_B_F.status();
    auto sim = TactileSimulator::create(params, *model, scene.solids);
    if (!sim) return sim.status();
    auto fuser = tactile::TactileFuser::create(params, *model);
    if (!fuser) return fuser.status();
    auto p = std::unique_ptr<TactilePath>(new TactilePath);
    p->T_F_B_ = T_B_F->inverse();
    p->sim_ = std::move(sim.value());
    p->fuser_ = std::move(fuser.value());
    for (std::size_t i = 0; i < 4; ++i) p->angles_[i] = scene.tactile.flipper_deg[i] * M_PI / 180.0;
    return p;
  }

  // One robot frame at time t: the base pose and flipper angles are published as the robot
  // would, then the frame goes through the fuser into the map.
  Status step(const RobotPoser& poser, double t, TraversabilityMap& map, TactileScores& s) {
    const Eigen::Isometry3d T_W_B = poser.footprintPose(t) * T_F_B_;
    if (Status st = poses_.add(t, T_W_B.translation(), Eigen::Quaterniond(T_W_B.linear())); !st)
      return st;
    if (Status st = flippers_.add(t, angles_); !st) return st;
    const tactile::RobotFrame frame = sim_->frame(T_W_B, angles_, t);
    auto fs = fuser_->fuse(frame, poses_, flippers_, map);
    if (!fs) return fs.status();
    ++s.frames;
    s.contacts += fs->contacts;
    s.filled += fs->filled;
    return Status::ok();
  }

 private:
  TactilePath() = default;
  Eigen::Isometry3d T_F_B_ = Eigen::Isometry3d::Identity();
  std::unique_ptr<TactileSimulator> sim_;
  std::unique_ptr<tactile::TactileFuser> fuser_;
  tactile::PoseBuffer poses_;
  tactile::FlipperBuffer flippers_;
  tactile::FlipperAngles angles_{};
};

}  // namespace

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
  std::unique_ptr<TactilePath> tactile;
  if (scene.tactile.enabled) {
    auto tp = TactilePath::create(scene, params);
    if (!tp)
      return Status(tp.status().code(),
                    "runScenario: " + scene.name + ": " + tp.status().message());
    tactile = std::move(tp.value());
    r.tactile.enabled = true;
  }
  // The truth around the whole path comes first, so that the rays can mark what they observe.
  auto t0 = std::chrono::steady_clock::now();
  const double radius = scene.score_radius_m;
  r.truth = std::make_unique<GroundTruth>(
      scene, params, r.map->resolution(),
      [&](double x, double y) { return scene.path.distanceTo(x, y) <= radius; });
  r.seconds_truth = secondsSince(t0);
  TruthObserver observer(*r.truth, *scene.solids, params.max_range_m);
  const Vlp16::RaySink sink = [&](const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                  double t_hit) { observer.ray(o, d, t_hit); };

  const double tactile_period = 1.0 / scene.tactile.rate_hz;
  int tactile_frames = 0;
  double last_stamp = 0;
  for (int k = 0; k < scans; ++k) {
    const double stamp = k * period;
    t0 = std::chrono::steady_clock::now();
    Vlp16Scan scan = sensor.scan(*scene.solids, pose_at, stamp, &sink);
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
    // The pads' frames until the next scan, in time order with the scans.
    for (; tactile && tactile_frames * tactile_period < stamp + period - 1e-9; ++tactile_frames) {
      t0 = std::chrono::steady_clock::now();
      const Status st = tactile->step(poser, tactile_frames * tactile_period, *r.map, r.tactile);
      r.tactile.seconds += secondsSince(t0);
      if (!st) {
        return Status(st.code(), "runScenario: " + scene.name + ": tactile frame " +
                                     std::to_string(tactile_frames) + ": " + st.message());
      }
    }
    last_stamp = stamp;
    ++r.scans;
    if (options.progress) {
      std::fprintf(stderr, "\r%s: scan %d/%d", scene.name.c_str(), k + 1, scans);
      std::fflush(stderr);
    }
  }
  if (options.progress) std::fprintf(stderr, "\n");

  t0 = std::chrono::steady_clock::now();
  observer.finish();
  r.seconds_truth += secondsSince(t0);

  // Score the band around the part of the path that was driven (all of it without a limit).
  t0 = std::chrono::steady_clock::now();
  const double until = scans < total ? last_stamp : scene.path.duration() + 1.0;
  ScoreSets sets = scoreMap(*r.map, *r.truth, scene, [&](double x, double y) {
    return scene.path.distanceTo(x, y, until) <= radius;
  });
  r.scores = std::move(sets.levels);
  r.kinds = sets.kinds;
  r.seconds_score = secondsSince(t0);
  r.failures = checkExpectations(scene, r.scores, r.kinds);
  if (tactile) {
    scoreTouchedVoxels(*r.map, *scene.solids, r.tactile);
    for (std::string& m : checkTactile(r.tactile)) r.failures.push_back(std::move(m));
  }
  return r;
}

}  // namespace octotrav::scenarios
