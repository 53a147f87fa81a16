#pragma once

#include <Eigen/Geometry>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "octree_trav/Status.h"

namespace octotrav::robot {

/// The robot's kinematic tree from its URDF (urdfdom): fixed joints and the flipper joints
/// (continuous, or revolute over 0..2pi) evaluated at given angles.
///
/// Supported joint types: fixed, continuous, revolute, prismatic. Floating and planar joints
/// are refused when the URDF is loaded (they have no single position). A revolute joint whose
/// limits span a full turn takes any angle (wrapped into its range); a narrower one refuses an
/// angle outside [lower, upper].
class RobotModel {
 public:
  static Result<std::shared_ptr<const RobotModel>> fromUrdfFile(const std::string& path);
  static Result<std::shared_ptr<const RobotModel>> fromUrdfString(const std::string& xml,
                                                                  const std::string& name);

  /// Name of the root link (the base frame B).
  const std::string& baseLink() const;
  /// Pose of `link` in the base frame, T_B_L, with the given joint positions [rad] by joint
  /// name; joints not given stand at 0. Refuses an unknown link or a non-finite angle.
  Result<Eigen::Isometry3d> linkPose(const std::string& link,
                                     const std::map<std::string, double>& joint_positions) const;
  /// Movable (non-fixed) joints by name.
  std::vector<std::string> movableJoints() const;
  bool hasLink(const std::string& link) const;

  /// Name of the robot as the URDF's <robot name=...> gives it.
  const std::string& name() const;
  /// All link names, sorted.
  std::vector<std::string> links() const;
  /// True when `joint` exists and is not fixed.
  bool isMovableJoint(const std::string& joint) const;
  /// Sum of the <inertial> masses of all links [kg] (0 when the URDF gives none).
  double totalMassKg() const;

  struct Impl;
  explicit RobotModel(std::unique_ptr<Impl> impl);
  ~RobotModel();

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace octotrav::robot
