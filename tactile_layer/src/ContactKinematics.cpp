#include "tactile_layer/ContactKinematics.h"

#include <cmath>

namespace octotrav::tactile {

int flipperIndex(const std::string& flipper) {
  const auto& names = flipperNames();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == flipper) return static_cast<int>(i);
  return -1;
}

Result<ContactKinematics> ContactKinematics::create(std::shared_ptr<const robot::RobotModel> model,
                                                    const ModuleRegistry& registry) {
  if (!model) return Status::invalid("ContactKinematics::create: no robot model");
  ContactKinematics k;
  k.model_ = std::move(model);
  const std::vector<std::string> movable = k.model_->movableJoints();
  auto has = [&](const std::string& j) {
    for (const auto& m : movable)
      if (m == j) return true;
    return false;
  };
  for (const auto& f : flipperNames()) {
    std::string joint;
    if (has(f + "_flipper_joint")) {
      joint = f + "_flipper_joint";
    } else if (has(f + "_joint")) {
      joint = f + "_joint";
    } else {
      int n = 0;
      for (const auto& m : movable)
        if (m.rfind(f + "_", 0) == 0) {
          joint = m;
          ++n;
        }
      if (n != 1) joint.clear();
    }
    if (!joint.empty()) k.joints_[f] = joint;
  }
  for (const auto& pad : registry.pads()) {
    if (!k.model_->hasLink(pad.link))
      return Status::invalid("ContactKinematics: pad '" + pad.name + "' is on link '" + pad.link +
                             "', which the URDF does not have");
    if (pad.kind == PadKind::kFlipper && k.flipperJoint(pad.flipper).empty())
      return Status::invalid("ContactKinematics: pad '" + pad.name + "': the URDF has no joint '" +
                             pad.flipper + "_flipper_joint' (or one movable joint named '" +
                             pad.flipper + "_...') for flipper '" + pad.flipper + "'");
  }
  return k;
}

std::string ContactKinematics::flipperJoint(const std::string& flipper) const {
  const auto it = joints_.find(flipper);
  return it == joints_.end() ? std::string() : it->second;
}

Result<Eigen::Isometry3d> ContactKinematics::padPose(const PadInfo& pad,
                                                     const FlipperAngles& angles) const {
  std::map<std::string, double> q;
  for (const auto& f : flipperNames()) {
    const auto it = joints_.find(f);
    if (it != joints_.end()) q[it->second] = angles[static_cast<std::size_t>(flipperIndex(f))];
  }
  return model_->linkPose(pad.link, q);
}

Result<std::vector<Eigen::Vector3d>> ContactKinematics::contactPointsBase(
    const PadInfo& pad, const FlipperAngles& angles) const {
  auto T_B_S = padPose(pad, angles);
  if (!T_B_S) return T_B_S.status();
  std::vector<Eigen::Vector3d> out;
  out.reserve(static_cast<std::size_t>(pad.geometry.cells()));
  for (int r = 0; r < pad.geometry.rows; ++r)
    for (int c = 0; c < pad.geometry.cols; ++c)
      out.push_back(T_B_S.value() * pad.geometry.contactPoint(r, c));
  return out;
}

PadSide ContactKinematics::groundFacingSide(double angle_rad) {
  // The tolerance keeps 90 and 270 deg (cos = +-1e-16 in floating point) on the bottom side.
  return std::cos(angle_rad) >= -1e-9 ? PadSide::kBottom : PadSide::kTop;
}

}  // namespace octotrav::tactile
