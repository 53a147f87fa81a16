#pragma once

#include <array>
#include <atomic>
#include <chrono>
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
#include "server/service/ScanThreadPolicy.h"
#include "server/service/TactileInput.h"

namespace octotrav::server {

/// The server's facade over the core's TraversabilityMap: validates input, folds scans and
/// tactile frames in, answers queries, saves and loads, and counts what it refused. It knows
/// nothing of DDS; the DDS adapter only converts and calls it. Thread-safe: queries run
/// concurrently with a change and read the last completed revision (see LeftRightMap).
class MapService {
 public:
  /// Gets every change that made a new revision, in revision order, whichever thread made it:
  /// the calls' (scans, touches, load, clear: also returned to the caller) and the service's
  /// own (the traversability refresh after idle input and before a save, `by_service`). Called
  /// while other changes are held off, so that a publisher that sends what it gets keeps the
  /// revisions in order; never under a lock queries wait for. It must not change the map.
  using ChangeListener = std::function<void(const MapChange&)>;

  /// @throws std::invalid_argument when params do not validate or config.refresh_every is 0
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
  Result<PathAnswer> pathCost(const std::vector<std::array<double, 3>>& polyline) const;
  Result<GridAnswer> grid2d(double height,
                            const std::optional<std::array<double, 4>>& bounds) const;

  // --- the traversability refresh (config.refresh_every) -----------------------------------
  /// Folds the pending scans into the scores now, as a change of its own (a new revision, the
  /// voxels whose score changed). @return the change; none when nothing was pending
  Result<std::optional<MapChange>> refreshPending();
  /// refreshPending() once scans are pending and none was folded in for config.refresh_idle_ms;
  /// the change goes to the listener.
  Status refreshIfIdle();
  /// How long until refreshIfIdle() has work (zero: now); none when nothing is pending or the
  /// idle refresh is off. The input loop's wait uses it.
  std::optional<std::chrono::milliseconds> untilIdleRefresh() const;
  /// Scans folded into the occupancy since the last traversability update.
  unsigned pendingScans() const;
  /// Replaces the listener (empty: none). Thread-safe.
  void setChangeListener(ChangeListener listener);

  // --- files and the whole map -------------------------------------------------------------
  /// Folds pending scans in (the change goes to the listener), then saves atomically to path
  /// (empty: the configured save_to), with no change in between. @return the file written
  Result<std::string> save(const std::string& path);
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
  /// Tells listener of every refusal, the service's and countRefusal()'s (empty: none).
  void setRefusalListener(InputCounters::RefusalListener listener) {
    counters_.setRefusalListener(std::move(listener));
  }
  /// Of the changes applied so far: the traversability updates the second copy took from the
  /// first, and those it had to compute itself (never, while the copies stay equal).
  /// With threads chosen per scan (config threads 0): the policy, to see what it measured.
  const ScanThreadPolicy& scanThreads() const { return scan_threads_; }
  std::size_t estimatesReplayed() const { return estimate_log_.replayed(); }
  std::size_t estimateMismatches() const { return estimate_log_.mismatches(); }

 private:
  Status refuse(const std::string& reason, Status s) const;
  Status checkStamp(double stamp_s, std::optional<double>& last, const char* what);
  Status checkPose(const PoseIn& p, const char* what) const;
  Status checkPoint(const TraversabilityMap& map, double x, double y, double z,
                    const char* what) const;
  /// Applies a change to the map; on_applied runs before readers can see the new revision
  /// (so that counters and revision agree for every reader).
  /// The change goes to the listener before another can be made.
  Result<MapChange> applyChange(const LeftRightMap::Change& change, bool report_all_surface_before,
                                const std::function<void()>& on_applied = {},
                                bool by_service = false);
  /// Hands a change to the listener.
  void report(const MapChange& change);

  RobotParams params_;
  MapServiceConfig config_;
  LeftRightMap map_;
  mutable InputCounters counters_;
  std::mutex inputs_mutex_;  // guards the last stamps and robot state below
  std::optional<double> last_scan_s_, last_pose_s_, last_flippers_s_;
  std::optional<PoseStampedIn> last_pose_;
  std::optional<FlippersIn> last_flippers_;
  std::unique_ptr<TactileInput> tactile_;  // guarded by inputs_mutex_
  // When the last scan was folded in (steady clock [ns]): the idle refresh waits from there.
  std::atomic<int64_t> last_scan_ns_{0};
  std::mutex listener_mutex_;
  ChangeListener listener_;  // guarded by listener_mutex_
  // The estimates the first copy computed in the change being applied, taken by the second copy
  // instead of computing them again (changes are serialised by the LeftRightMap's writer lock).
  EstimateLog estimate_log_;
  ScanThreadPolicy scan_threads_{MapServiceConfig::kAutoMaxThreads};
};

}  // namespace octotrav::server
