#pragma once

#include <string>
#include <vector>

#include "octree_trav/RobotParams.h"
#include "octree_trav/Status.h"
#include "tactile_layer/PadGeometry.h"

namespace octotrav::tactile {

/// What a module is on the robot, from its pad name in the robot config.
enum class PadKind { kChassis, kFlipper };
enum class PadSide { kNone, kTop, kBottom };

/// One configured module: its id, pad name ("chassis", "fl_top", "br_bottom", ...), URDF link,
/// geometry and, for a flipper pad, which flipper ("fl", "fr", "bl", "br") and side.
struct PadInfo {
  std::string id;
  std::string name;
  std::string link;
  PadKind kind = PadKind::kChassis;
  std::string flipper;  ///< empty for the chassis
  PadSide side = PadSide::kNone;
  PadGeometry geometry;
};

/// The robot's tactile modules by id (RobotParams::tactile_modules). Ids compare
/// case-insensitively (MAC addresses are written both ways).
class ModuleRegistry {
 public:
  /// Refuses a module with an empty or repeated id, a pad name that is not "chassis" or
  /// "<fl|fr|bl|br>_<top|bottom>", or a non-positive size; the message names the module.
  static Result<ModuleRegistry> fromParams(const RobotParams& params);

  /// The module with this id, nullptr when unknown.
  const PadInfo* find(const std::string& id) const;
  /// The module with this pad name, nullptr when not configured.
  const PadInfo* findByName(const std::string& name) const;
  const std::vector<PadInfo>& pads() const { return pads_; }

  static std::string normaliseId(const std::string& id);

 private:
  std::vector<PadInfo> pads_;
};

/// The four flipper names in a fixed order.
const std::vector<std::string>& flipperNames();

}  // namespace octotrav::tactile
