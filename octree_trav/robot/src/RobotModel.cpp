#include "octree_trav/robot/RobotModel.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <mutex>
#include <sstream>

namespace octotrav::robot {

namespace {

constexpr double kTwoPi = 6.283185307179586;

/// urdfdom reports why a file does not parse through console_bridge (stderr by default);
/// this handler collects those lines so that they end up in our Status message instead.
class UrdfLogCapture : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!text_.empty()) text_ += "; ";
      text_ += text;
    }
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

Eigen::Isometry3d toEigen(const urdf::Pose& pose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  T.linear() = q.normalized().toRotationMatrix();
  return T;
}

std::string fmt(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

struct RobotModel::Impl {
  enum class Motion { kFixed, kRevolute, kPrismatic };
  struct Joint {
    std::string name;
    std::string parent_link;
    Motion motion = Motion::kFixed;
    Eigen::Isometry3d T_parent_joint = Eigen::Isometry3d::Identity();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    bool limited = false;  // revolute narrower than a full turn, prismatic
    bool wraps = false;    // revolute spanning a full turn
    double lower = 0.0;
    double upper = 0.0;
  };

  std::string name;
  std::string root;
  std::map<std::string, Joint> joints;                 // by joint name
  std::map<std::string, std::string> parent_joint_of;  // link -> joint ("" for the root)
  double total_mass_kg = 0.0;
};

RobotModel::RobotModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RobotModel::~RobotModel() = default;

Result<std::shared_ptr<const RobotModel>> RobotModel::fromUrdfFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::notFound("RobotModel::fromUrdfFile: cannot open URDF '" + path + "'");
  std::ostringstream xml;
  xml << in.rdbuf();
  if (in.bad()) return Status::io("RobotModel::fromUrdfFile: cannot read URDF '" + path + "'");
  return fromUrdfString(xml.str(), path);
}

Result<std::shared_ptr<const RobotModel>> RobotModel::fromUrdfString(const std::string& xml,
                                                                     const std::string& name) {
  const std::string where = "RobotModel: URDF '" + name + "'";
  urdf::ModelInterfaceSharedPtr model;
  std::string reason;
  {
    // console_bridge's handler is process-wide: one parse at a time swaps it.
    static std::mutex parse_mutex;
    std::lock_guard<std::mutex> lock(parse_mutex);
    UrdfLogCapture capture;
    console_bridge::useOutputHandler(&capture);
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      model.reset();
      capture.log(e.what(), console_bridge::CONSOLE_BRIDGE_LOG_ERROR, "", 0);
    }
    console_bridge::restorePreviousOutputHandler();
    reason = capture.text();
  }
  if (!model) {
    return Status::badFile(where + " does not parse" +
                           (reason.empty() ? std::string() : ": " + reason));
  }
  if (!model->getRoot()) return Status::badFile(where + " has no root link");

  auto impl = std::make_unique<Impl>();
  impl->name = model->getName();
  impl->root = model->getRoot()->name;
  std::vector<urdf::LinkSharedPtr> links;
  model->getLinks(links);
  for (const auto& link : links) {
    impl->parent_joint_of[link->name] = link->parent_joint ? link->parent_joint->name : "";
    if (link->inertial) impl->total_mass_kg += link->inertial->mass;
  }
  for (const auto& [joint_name, joint] : model->joints_) {
    Impl::Joint j;
    j.name = joint_name;
    j.parent_link = joint->parent_link_name;
    j.T_parent_joint = toEigen(joint->parent_to_joint_origin_transform);
    const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
    switch (joint->type) {
      case urdf::Joint::FIXED:
        j.motion = Impl::Motion::kFixed;
        break;
      case urdf::Joint::CONTINUOUS:
        j.motion = Impl::Motion::kRevolute;
        break;
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::PRISMATIC:
        j.motion = joint->type == urdf::Joint::REVOLUTE ? Impl::Motion::kRevolute
                                                        : Impl::Motion::kPrismatic;
        if (!joint->limits) {
          return Status::badFile(where + ": joint '" + joint_name + "' has no <limit>");
        }
        j.lower = joint->limits->lower;
        j.upper = joint->limits->upper;
        if (!(std::isfinite(j.lower) && std::isfinite(j.upper) && j.lower <= j.upper)) {
          return Status::badFile(where + ": joint '" + joint_name + "' has limits [" +
                                 fmt(j.lower) + ", " + fmt(j.upper) + "]");
        }
        j.wraps = j.motion == Impl::Motion::kRevolute && j.upper - j.lower >= kTwoPi - 1e-6;
        j.limited = !j.wraps;
        break;
      default:
        return Status::badFile(where + ": joint '" + joint_name +
                               "' is floating or planar; only fixed, continuous, revolute and "
                               "prismatic joints are supported");
    }
    if (j.motion != Impl::Motion::kFixed) {
      if (!(axis.allFinite() && axis.norm() > 1e-9)) {
        return Status::badFile(where + ": joint '" + joint_name + "' has a zero axis");
      }
      j.axis = axis.normalized();
    }
    impl->joints.emplace(joint_name, std::move(j));
  }
  return std::shared_ptr<const RobotModel>(std::make_shared<RobotModel>(std::move(impl)));
}

const std::string& RobotModel::baseLink() const { return impl_->root; }
const std::string& RobotModel::name() const { return impl_->name; }
double RobotModel::totalMassKg() const { return impl_->total_mass_kg; }

bool RobotModel::hasLink(const std::string& link) const {
  return impl_->parent_joint_of.count(link) != 0;
}

std::vector<std::string> RobotModel::links() const {
  std::vector<std::string> out;
  for (const auto& entry : impl_->parent_joint_of) out.push_back(entry.first);
  return out;
}

bool RobotModel::isMovableJoint(const std::string& joint) const {
  const auto it = impl_->joints.find(joint);
  return it != impl_->joints.end() && it->second.motion != Impl::Motion::kFixed;
}

std::vector<std::string> RobotModel::movableJoints() const {
  std::vector<std::string> out;
  for (const auto& [name, joint] : impl_->joints)
    if (joint.motion != Impl::Motion::kFixed) out.push_back(name);
  return out;
}

Result<Eigen::Isometry3d> RobotModel::linkPose(
    const std::string& link, const std::map<std::string, double>& joint_positions) const {
  const auto found = impl_->parent_joint_of.find(link);
  if (found == impl_->parent_joint_of.end()) {
    return Status::invalid("RobotModel::linkPose: unknown link '" + link + "' in robot '" +
                           impl_->name + "'");
  }
  // Check every given position first, so that a typo in a joint name is never ignored.
  for (const auto& [joint_name, position] : joint_positions) {
    const auto joint = impl_->joints.find(joint_name);
    if (joint == impl_->joints.end()) {
      return Status::invalid("RobotModel::linkPose: unknown joint '" + joint_name + "'");
    }
    if (joint->second.motion == Impl::Motion::kFixed) {
      return Status::invalid("RobotModel::linkPose: joint '" + joint_name +
                             "' is fixed and takes no position");
    }
    if (!std::isfinite(position)) {
      return Status::invalid("RobotModel::linkPose: joint '" + joint_name + "' position is " +
                             fmt(position) + ", must be finite");
    }
    const auto& j = joint->second;
    if (j.limited && (position < j.lower - 1e-9 || position > j.upper + 1e-9)) {
      return Status::outOfRange("RobotModel::linkPose: joint '" + joint_name + "' position " +
                                fmt(position) + " is outside its limits [" + fmt(j.lower) + ", " +
                                fmt(j.upper) + "]");
    }
  }

  // Walk from the link up to the root, composing T_parent_child on the left.
  Eigen::Isometry3d T_B_L = Eigen::Isometry3d::Identity();
  std::string current = link;
  for (std::size_t depth = 0; depth <= impl_->joints.size(); ++depth) {
    const std::string& joint_name = impl_->parent_joint_of.at(current);
    if (joint_name.empty()) return T_B_L;
    const Impl::Joint& j = impl_->joints.at(joint_name);
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    const auto given = joint_positions.find(joint_name);
    double q = given == joint_positions.end() ? 0.0 : given->second;
    if (j.wraps) q = j.lower + std::fmod(std::fmod(q - j.lower, kTwoPi) + kTwoPi, kTwoPi);
    if (j.motion == Impl::Motion::kRevolute) {
      motion.linear() = Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
    } else if (j.motion == Impl::Motion::kPrismatic) {
      motion.translation() = q * j.axis;
    }
    T_B_L = j.T_parent_joint * motion * T_B_L;
    current = j.parent_link;
  }
  // urdfdom refuses cycles; reaching here means the tree is broken.
  return Status(StatusCode::kInternal, "RobotModel::linkPose: no path from '" + link +
                                           "' to the root link '" + impl_->root + "'");
}

}  // namespace octotrav::robot
