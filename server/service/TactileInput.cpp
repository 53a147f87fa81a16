#include "server/service/TactileInput.h"

#ifdef OCTOTRAV_HAVE_TACTILE
#include <Eigen/Geometry>

#include "octree_trav/robot/RobotModel.h"
#include "tactile_layer/FlipperBuffer.h"
#include "tactile_layer/PoseBuffer.h"
#include "tactile_layer/TactileFrame.h"
#include "tactile_layer/TactileFuser.h"
#endif

namespace octotrav::server {

#ifdef OCTOTRAV_HAVE_TACTILE

struct TactileInput::Impl {
  tactile::PoseBuffer poses;
  tactile::FlipperBuffer flippers;
  std::unique_ptr<tactile::TactileFuser> fusers[2];
};

TactileInput::TactileInput(const RobotParams& params) : impl_(std::make_unique<Impl>()) {
  if (params.urdf_path.empty()) {
    availability_ = Status::invalid("tactile: the robot configuration names no URDF");
    return;
  }
  auto model = robot::RobotModel::fromUrdfFile(params.urdf_path);
  if (!model) {
    availability_ = model.status();
    return;
  }
  for (auto& f : impl_->fusers) {
    auto fuser = tactile::TactileFuser::create(params, model.value());
    if (!fuser) {
      availability_ = fuser.status();
      return;
    }
    f = std::move(fuser.value());
  }
}

void TactileInput::addPose(const PoseStampedIn& p) {
  impl_->poses.add(p.stamp_s, Eigen::Vector3d(p.pose.x, p.pose.y, p.pose.z),
                   Eigen::Quaterniond(p.pose.qw, p.pose.qx, p.pose.qy, p.pose.qz));
}

void TactileInput::addFlippers(const FlippersIn& f) {
  impl_->flippers.add(f.stamp_s, f.angles_rad);
}

Result<TactileOutcome> TactileInput::fuse(const TactileIn& frame, TraversabilityMap& map,
                                          bool first) {
  if (!availability_.isOk()) return availability_;
  tactile::RobotFrame robot_frame;
  tactile::ModuleFrame m;
  m.module_id = frame.module_id;
  m.stamp_s = frame.stamp_s;
  m.rows = frame.rows;
  m.cols = frame.cols;
  m.raw.assign(frame.raw.begin(), frame.raw.end());
  robot_frame.modules.push_back(std::move(m));
  auto r = impl_->fusers[first ? 0 : 1]->fuse(robot_frame, impl_->poses, impl_->flippers, map);
  if (!r) return r.status();
  TactileOutcome out;
  out.contacts = r->contacts;
  out.touches = r->touches;
  out.touched = r->touched;
  out.refused = r->refused;
  if (!r->messages.empty()) out.refusal = r->messages.front();
  return out;
}

bool TactileInput::built() { return true; }

#else

struct TactileInput::Impl {};

TactileInput::TactileInput(const RobotParams&)
    : availability_(StatusCode::kInternal, "tactile layer not built") {}
void TactileInput::addPose(const PoseStampedIn&) {}
void TactileInput::addFlippers(const FlippersIn&) {}
Result<TactileOutcome> TactileInput::fuse(const TactileIn&, TraversabilityMap&, bool) {
  return availability_;
}
bool TactileInput::built() { return false; }

#endif

TactileInput::~TactileInput() = default;

}  // namespace octotrav::server
