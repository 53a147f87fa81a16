#pragma once

#include <Eigen/Geometry>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "octree_trav/Status.h"
#include "octree_trav/robot/RobotModel.h"
#include "tactile_layer/FlipperBuffer.h"
#include "tactile_layer/ModuleRegistry.h"

namespace octotrav::tactile {

/// Carries contact points from a pad's frame S into the base frame B through the URDF: the pad's
/// link (RobotParams' module `link`) with fixed joints and the flipper joints at their measured
/// angles. The joint of flipper `fl` is the movable joint named `fl_flipper_joint`, else
/// `fl_joint`, else the only movable joint whose name starts with `fl_`.
class ContactKinematics {
 public:
  /// Refuses a pad whose link is not in the model, or a flipper pad whose flipper has no joint.
  static Result<ContactKinematics> create(std::shared_ptr<const robot::RobotModel> model,
                                          const ModuleRegistry& registry);

  /// T_B_S of a pad at these flipper angles [rad].
  Result<Eigen::Isometry3d> padPose(const PadInfo& pad, const FlipperAngles& angles_rad) const;
  /// p_B of every contact point of the pad, row-major.
  Result<std::vector<Eigen::Vector3d>> contactPointsBase(const PadInfo& pad,
                                                         const FlipperAngles& angles_rad) const;

  /// The flipper side facing the ground at a flipper angle: the bottom side while cos(angle) >= 0
  /// (0..90 deg and 270..360 deg: the flipper's underside points down), the top side while
  /// cos(angle) < 0 (past 90 deg the flipper has swung over and its top side faces down).
  static PadSide groundFacingSide(double angle_rad);

  /// The joint driving flipper `fl`, `fr`, `bl` or `br` (empty when the model has none).
  std::string flipperJoint(const std::string& flipper) const;
  const robot::RobotModel& model() const { return *model_; }

 private:
  std::shared_ptr<const robot::RobotModel> model_;
  std::map<std::string, std::string> joints_;  // flipper name -> joint name
};

/// Index of a flipper name in flipperNames() (and FlipperAngles), -1 when unknown.
int flipperIndex(const std::string& flipper);

}  // namespace octotrav::tactile
