#pragma once

#include <memory>
#include <string>

#include "octree_trav/RobotParams.h"
#include "octree_trav/Status.h"
#include "octree_trav/TraversabilityMap.h"
#include "server/service/MapServiceTypes.h"

namespace octotrav::server {

/// What fusing one tactile frame did.
struct TactileOutcome {
  std::size_t contacts = 0;  ///< contact points above the pressure threshold
  std::size_t touches = 0;   ///< touch observations passed to the map (0: map unchanged)
  std::size_t touched = 0;   ///< voxels marked touched
  std::size_t refused = 0;   ///< module frames the tactile layer refused
  std::string refusal;       ///< its first message when refused > 0
};

/// The tactile side of the server: the base poses and flipper angles over time and the
/// tactile layer's fusion (tactile_layer/TactileFuser), one fuser for each copy of the map so
/// that the left-right map folds every frame into both copies alike. Built without the tactile
/// layer, every frame is refused with "tactile layer not built".
class TactileInput {
 public:
  explicit TactileInput(const RobotParams& params);
  ~TactileInput();
  TactileInput(const TactileInput&) = delete;
  TactileInput& operator=(const TactileInput&) = delete;

  /// Ok when frames can be fused; otherwise why not.
  const Status& availability() const { return availability_; }
  /// Whether this build has the tactile layer (without it availability() is never ok).
  static bool built();
  void addPose(const PoseStampedIn& pose);
  void addFlippers(const FlippersIn& flippers);
  /// Fuses one frame into map; `first` names the copy (see LeftRightMap).
  Result<TactileOutcome> fuse(const TactileIn& frame, TraversabilityMap& map, bool first);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Status availability_;
};

}  // namespace octotrav::server
