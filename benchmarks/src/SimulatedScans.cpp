#include "SimulatedScans.h"

#include <cmath>

#include "scenarios/RobotPoser.h"
#include "scenarios/ScenarioRunner.h"
#include "scenarios/SceneFiles.h"
#include "scenarios/SceneLoader.h"
#include "scenarios/Vlp16.h"

namespace octotrav::bench {

struct SimulatedScans::Impl {
  scenarios::Scene scene;
  std::unique_ptr<scenarios::RobotPoser> poser;
  std::unique_ptr<scenarios::Vlp16> sensor;
  double period = 0.1;
  int total = 0;
  int next = 0;
};

SimulatedScans::SimulatedScans(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SimulatedScans::~SimulatedScans() = default;

Result<std::unique_ptr<SimulatedScans>> SimulatedScans::open(const std::string& scene_arg,
                                                             const RobotParams& robot,
                                                             Options options) {
  const std::string file = scenarios::resolveSceneFile(scene_arg);
  if (file.empty()) return Status::notFound("no scene file or shipped scene '" + scene_arg + "'");
  auto scene = scenarios::loadScene(file);
  if (!scene) return scene.status();
  auto impl = std::make_unique<Impl>();
  impl->scene = std::move(scene.value());
  if (options.speed_mps > 0) {
    auto wps = impl->scene.path.waypoints();
    for (auto& w : wps) w.speed_mps = options.speed_mps;
    impl->scene.path = scenarios::RobotPath(wps);
  }
  impl->poser = std::make_unique<scenarios::RobotPoser>(*impl->scene.solids, impl->scene.path,
                                                        scenarios::sensorMount(impl->scene, robot));
  impl->sensor = std::make_unique<scenarios::Vlp16>(impl->scene.sensor);
  impl->period = 1.0 / impl->scene.sensor.rate_hz;
  impl->total = static_cast<int>(std::floor(impl->scene.path.duration() / impl->period + 1e-9)) + 1;
  if (options.max_scans > 0) impl->total = std::min(impl->total, options.max_scans);
  return std::unique_ptr<SimulatedScans>(new SimulatedScans(std::move(impl)));
}

int SimulatedScans::total() const { return impl_->total; }
double SimulatedScans::sceneResolution() const { return impl_->scene.resolution_m; }
double SimulatedScans::sceneMaxRange() const { return impl_->scene.max_range_m; }

bool SimulatedScans::next(RecordedScan& out) {
  if (impl_->next >= impl_->total) return false;
  const double stamp = impl_->next * impl_->period;
  ++impl_->next;
  const auto& poser = *impl_->poser;
  scenarios::Vlp16Scan scan = impl_->sensor->scan(
      *impl_->scene.solids, [&](double t) { return poser.sensorPose(t); }, stamp);
  const Eigen::Quaterniond q(scan.T_W_S.linear());
  const Eigen::Vector3d p = scan.T_W_S.translation();
  out.stamp_s = stamp;
  out.T_W_S =
      octomap::pose6d(octomap::point3d(float(p.x()), float(p.y()), float(p.z())),
                      octomath::Quaternion(float(q.w()), float(q.x()), float(q.y()), float(q.z())));
  out.points_sensor = std::move(scan.points_sensor);
  return true;
}

}  // namespace octotrav::bench
