#pragma once

#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "octree_trav/RobotParams.h"
#include "octree_trav/Status.h"
#include "octree_trav/TraversabilityMap.h"
#include "octree_trav/robot/RobotModel.h"
#include "tactile_layer/ContactKinematics.h"
#include "tactile_layer/FlipperBuffer.h"
#include "tactile_layer/FrameValidator.h"
#include "tactile_layer/PadCalibration.h"
#include "tactile_layer/PoseBuffer.h"
#include "tactile_layer/TactileFrame.h"

namespace octotrav::tactile {

/// What fusing frames did (one call, or summed over a fuser's life).
struct FusionStats {
  std::size_t frames = 0;      ///< module frames received
  std::size_t accepted = 0;    ///< module frames whose contacts were considered
  std::size_t refused = 0;     ///< module frames refused (reasons in `reasons`)
  std::size_t duplicates = 0;  ///< module frames seen before (same id and stamp): not fused again
  std::size_t off_ground = 0;  ///< flipper frames of the side facing up (not fused)
  std::size_t contacts = 0;    ///< contact points above the pressure threshold
  std::size_t touches = 0;     ///< touch observations passed to the map (one per voxel and frame)
  std::size_t touched = 0;     ///< voxels marked touched (TouchStats)
  std::size_t filled = 0;      ///< surface voxels filled in where the LiDAR saw no ground
  std::size_t touches_refused = 0;  ///< touches the map refused (outside its range)
  RefusalCounts reasons;
  std::vector<std::string> messages;  ///< the refusal messages, in order (at most kMaxMessages)

  static constexpr std::size_t kMaxMessages = 50;
  void add(const FusionStats& other);
  std::string summary() const;
};

/// A contact the layer decided to fuse, with what it measured (for tests and pictures).
struct FusedContact {
  std::string pad;
  double stamp_s = 0.0;
  int row = 0, col = 0;
  Eigen::Vector3d p_W;
  double pressure_kpa = 0.0;
  bool saturated = false;
};

/// Decides which contacts go into the map, and fuses them through
/// TraversabilityMap::applyTouches (docs/tactile.md, "Fusion"):
///  1. each module frame is checked (FrameValidator); a refused one is counted with its reason;
///  2. a frame whose (module id, stamp) was fused before is a duplicate: counted, not fused;
///  3. a flipper pad on the side facing up (ContactKinematics::groundFacingSide) is not fused;
///  4. the frame is calibrated; its contacts above RobotParams::tactile_pressure_threshold_kpa are
///     carried into the map frame with the base pose at the frame's stamp (PoseBuffer) and the
///     flipper angles at that stamp (FlipperBuffer); no pose or angle: refused and counted;
///  5. of the contacts of one module frame that fall in the same map column (voxel x and y), the
///     first is fused: one module frame touches a voxel once, so k frames over a voxel give
///     sigma2 = 1 / (1/sigma2_lidar + k / tactile_variance).
///
/// Not thread-safe: one fuser per map, called under the map's write lock.
class TactileFuser {
 public:
  struct Config {
    FrameValidator::Config validator;
    double pressure_threshold_kpa = 2.0;  ///< from RobotParams
    std::size_t duplicate_memory = 256;   ///< stamps remembered per module for the duplicate test
  };

  /// Loads the calibration from params.calibration_path and the modules from params.
  static Result<std::unique_ptr<TactileFuser>> create(
      const RobotParams& params, std::shared_ptr<const robot::RobotModel> model);
  static Result<std::unique_ptr<TactileFuser>> create(
      const RobotParams& params, std::shared_ptr<const robot::RobotModel> model,
      PadCalibration calibration, Config config);

  /// Fuses one robot frame. Bad module frames are refused and counted, never fused; the call
  /// itself fails only when the map refuses the whole batch.
  Result<FusionStats> fuse(const RobotFrame& frame, const PoseBuffer& poses,
                           const FlipperBuffer& flippers, TraversabilityMap& map);

  const FusionStats& totals() const { return totals_; }
  const ModuleRegistry& registry() const { return validator_.registry(); }
  const PadCalibration& calibration() const { return calibration_; }
  const ContactKinematics& kinematics() const { return kinematics_; }
  const Config& config() const { return config_; }

 private:
  // Steps 1-5: the contacts fuse() passes to the map (remembers the frames as fused).
  std::vector<FusedContact> selectContacts(const RobotFrame& frame, const PoseBuffer& poses,
                                           const FlipperBuffer& flippers,
                                           const TraversabilityMap& map, FusionStats* stats);
  TactileFuser(FrameValidator validator, PadCalibration calibration, ContactKinematics kinematics,
               Config config);
  bool seenBefore(const std::string& id, double stamp_s) const;
  void remember(const std::string& id, double stamp_s);

  FrameValidator validator_;
  PadCalibration calibration_;
  ContactKinematics kinematics_;
  Config config_;
  FusionStats totals_;
  std::map<std::string, std::deque<double>> seen_;  // module id -> stamps fused
};

}  // namespace octotrav::tactile
