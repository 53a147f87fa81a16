#pragma once

#include <cstddef>
#include <string>

#include "octree_trav/RobotParams.h"
#include "octree_trav/Status.h"
#include "octree_trav/TraversabilityMap.h"

namespace octotrav::tactile {

/// What fusing a scan sequence folder's tactile records did.
struct RecordFusionStats {
  std::size_t frames = 0, refused = 0, duplicates = 0, contacts = 0, touched = 0, filled = 0;
  std::string summary;
};

/// Fuses the tactile and flipper records of a scan sequence folder, if it holds any.
///
/// The folder may hold `tactile.csv` (module frames), `flippers.csv` (flipper angles) and
/// `base_poses.csv` (base poses in the map frame); formats in TactileRecords.h and
/// docs/tactile.md. Without `tactile.csv` nothing is done (all counts 0). With it,
/// `base_poses.csv` is required; `flippers.csv` is needed for flipper pads (without it their
/// frames are refused and counted). The robot's URDF and calibration come from params.
/// @return the counts; an error (map unchanged) when a record file is unreadable or malformed,
///         or the robot's URDF or calibration cannot be loaded.
Result<RecordFusionStats> fuseSequenceRecords(const std::string& folder, const RobotParams& params,
                                              TraversabilityMap& map);

}  // namespace octotrav::tactile
