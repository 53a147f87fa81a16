#pragma once

#include <array>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "octree_trav/RobotParams.h"
#include "octree_trav/Status.h"
#include "server/service/InputCounters.h"
#include "server/service/LeftRightMap.h"
#include "server/service/MapServiceConfig.h"
#include "server/service/MapServiceTypes.h"
#include "server/service/TactileInput.h"

namespace octotrav::server {

/// The server's facade over the core's TraversabilityMap: validates input, folds scans and
/// tactile frames in, answers queries, saves and loads, and counts what it refused. It knows
/// nothing of DDS; the DDS adapter only converts and calls it. Thread-safe: queries run
/// concurrently with a change and read the last completed revision (see LeftRightMap).
class MapService {
 public:
  /// @throws std::invalid_argument when params do not validate
  MapService(const RobotParams& params, MapServiceConfig config);
  ~MapService();

  // --- inputs (each refusal is counted under its reason and leaves the map unchanged) -------
  Result<MapChange> insertScan(const ScanIn& scan);
  Status setPose(const PoseStampedIn& pose);
  Status setFlippers(const FlippersIn& flippers);
  Result<MapChange> insertTactile(const TactileIn& frame);

  // --- queries -----------------------------------------------------------------------------
  Result<VoxelList> queryPoints(const std::vector<std::array<double, 3>>& points) const;
  Result<VoxelList> queryColumn(double x, double y) const;
  Result<BoxPage> queryBox(const std::array<double, 3>& lo, const std::array<double, 3>& hi,
                           uint32_t offset, uint32_t limit) const;
  Result<PathCost> pathCost(const std::vector<std::array<double, 3>>& polyline) const;
  Result<GridAnswer> grid2d(double height,
                            const std::optional<std::array<double, 4>>& bounds) const;

  // --- files and the whole map -------------------------------------------------------------
  /// Saves atomically to path (empty: the configured save_to). @return the file written
  Result<std::string> save(const std::string& path) const;
  /// Replaces the map by a TravOcTree file; a file that is not one is refused, map unchanged.
  Result<MapChange> load(const std::string& path);
  Result<MapChange> clear();

  ServiceStats stats() const;
  uint64_t revision() const { return map_.revision(); }
  const RobotParams& params() const { return params_; }
  const MapServiceConfig& config() const { return config_; }
  /// Counts a refusal found outside the service (a malformed sample in the adapter).
  void countRefusal(const std::string& reason, const std::string& message) {
    counters_.refused(reason, message);
  }

 private:
  Status refuse(const std::string& reason, Status s) const;
  Status checkStamp(double stamp_s, std::optional<double>& last, const char* what);
  Status checkPose(const PoseIn& p, const char* what) const;
  Status checkPoint(const TraversabilityMap& map, double x, double y, double z,
                    const char* what) const;
  /// Applies a change to the map; on_applied runs before readers can see the new revision
  /// (so that counters and revision agree for every reader).
  Result<MapChange> applyChange(const LeftRightMap::Change& change, bool report_all_surface_before,
                                const std::function<void()>& on_applied = {});

  RobotParams params_;
  MapServiceConfig config_;
  LeftRightMap map_;
  mutable InputCounters counters_;
  std::mutex inputs_mutex_;  // guards the last stamps and robot state below
  std::optional<double> last_scan_s_, last_pose_s_, last_flippers_s_;
  std::optional<PoseStampedIn> last_pose_;
  std::optional<FlippersIn> last_flippers_;
  std::unique_ptr<TactileInput> tactile_;  // guarded by inputs_mutex_
};

}  // namespace octotrav::server
