#pragma once

#include <octomap/Pointcloud.h>
#include <octomap/math/Pose6D.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "octree_trav/ChangedVoxels.h"
#include "octree_trav/ColumnFreeDepth.h"
#include "octree_trav/DirtyCells.h"
#include "octree_trav/EstimateLog.h"
#include "octree_trav/FootprintStateCache.h"
#include "octree_trav/Grid2D.h"
#include "octree_trav/InsertionMode.h"
#include "octree_trav/PredictionMemo.h"
#include "octree_trav/RobotParams.h"
#include "octree_trav/ScanInsertStats.h"
#include "octree_trav/Status.h"
#include "octree_trav/TravOcTree.h"
#include "octree_trav/TraversabilityEstimator.h"
#include "octree_trav/TreePathCursor.h"
#include "octree_trav/VoxelAnswer.h"
#include "octree_trav/VoxelIndex.h"
#include "octree_trav/insertion/ScanInserter.h"

namespace octotrav {

/// A contact the tactile layer measured, in the map frame.
struct TouchObservation {
  double x = 0, y = 0, z = 0;  ///< contact point [m, map frame]
  double stamp_s = 0;          ///< time of the frame [s]
};

struct TouchStats {
  std::size_t touched = 0;  ///< voxels marked touched
  std::size_t filled = 0;   ///< surface voxels created where the LiDAR saw no ground
  std::size_t refused = 0;  ///< contacts outside the octree's range or non-finite
  std::size_t voxels_recomputed = 0;
};

/// Counts over the whole map (octotrav info, the status topic).
struct MapCounts {
  std::size_t leaf_nodes = 0;  ///< leaf nodes of the tree (pruned ones count once)
  std::size_t inner_nodes = 0;
  std::size_t free_voxels = 0;  ///< equation (2), leaf nodes
  std::size_t occupied_voxels = 0;
  std::size_t unknown_voxels = 0;  ///< leaf nodes between m_free and m_occ or too uncertain
  std::size_t surface_voxels = 0;
  std::size_t traversable = 0;
  std::size_t non_traversable = 0;
  std::size_t unknown_surface = 0;
  std::size_t touched = 0;
  double min[3] = {0, 0, 0};  ///< bounds of known space [m]
  double max[3] = {0, 0, 0};
  std::size_t memory_bytes = 0;  ///< tree memory as OctoMap's memoryUsage() counts it
};

/// The core's facade: one traversability map (the octree, its index and the estimator). The
/// offline tool, the scenario runner and the server's MapService all work through it.
class TraversabilityMap {
 public:
  /// @throws std::invalid_argument when params do not validate
  explicit TraversabilityMap(const RobotParams& params);
  /// Takes over a tree read from a file (its resolution wins over params.resolution_m) and
  /// recomputes what is derived from it (index; scores are kept as stored).
  TraversabilityMap(const RobotParams& params, std::unique_ptr<TravOcTree> tree);

  static Result<std::unique_ptr<TraversabilityMap>> load(const std::string& path,
                                                         const RobotParams& params);
  Status save(const std::string& path) const;

  /// Inserts one scan. @param points_sensor points in the sensor frame [m]
  /// @param T_W_S the sensor pose in the map frame (unit quaternion)
  /// Bad points are dropped and counted; a bad pose refuses the whole scan (map unchanged).
  Result<ScanInsertStats> insertScan(const octomap::Pointcloud& points_sensor,
                                     const octomap::pose6d& T_W_S);
  /// Same, with points already in the map frame and the sensor origin in the map frame.
  Result<ScanInsertStats> insertScanWorld(const octomap::Pointcloud& points_world,
                                          const octomap::point3d& origin);

  /// Fast (the default) or exact per-ray insertion (InsertionMode.h).
  void setInsertionMode(InsertionMode mode) { mode_ = mode; }
  InsertionMode insertionMode() const { return mode_; }
  /// Threads of the free-space casting and of the traversability update (the result does not
  /// depend on the count). Default 2.
  void setThreads(unsigned threads) { threads_ = std::max(1u, threads); }
  unsigned threads() const { return threads_; }
  /// Threads of a batch of point queries' predictions (queryPoints; the answers do not depend
  /// on the count). Default 2. Apart from setThreads, so that a server can leave a core to its
  /// queries while scans stream in and still answer a large batch on two.
  void setQueryThreads(unsigned threads) { query_threads_ = std::max(1u, threads); }
  unsigned queryThreads() const { return query_threads_; }

  /// The traversability update of inserted scans runs once every `scans` scans: 1 (the
  /// default) after each scan, 0 only when refreshTraversability() is called. In between, the
  /// occupancy, the index and the heights are current, and the scores are those of the last
  /// update (a voxel first seen since has none yet). The update folds in every pending scan at
  /// once, so a stretch of scans that keep changing the same ground is estimated once; the
  /// result equals a full recomputation either way. Touches and recomputeAll() update at once.
  void setRefreshEvery(unsigned scans);
  unsigned refreshEvery() const { return refresh_every_; }
  /// Runs the pending traversability update now; returns the number of voxels recomputed.
  /// When something was pending this is a change of its own: revision() goes up and
  /// lastChangedVoxels() is what the update changed (no voxel of the scans before it).
  std::size_t refreshTraversability();
  /// Of the voxels the last update recomputed: the surface voxels whose support stayed at the
  /// footprint radius, and those whose support grew past it (ScanInsertStats says the same).
  std::size_t lastRecomputedFootprint() const { return last_footprint_; }
  std::size_t lastRecomputedGrown() const { return last_grown_; }
  /// Scans inserted since the last traversability update.
  unsigned pendingScans() const { return pending_scans_; }
  /// Whether changes wait for the traversability update (save() refuses until it ran).
  bool traversabilityPending() const { return !pending_.empty() || !pending_depth_.empty(); }

  /// Folds tactile contacts in (docs/design.md section 3): touched flags and counts, blind-spot
  /// fill, then the neighbourhood recomputed.
  Result<TouchStats> applyTouches(const std::vector<TouchObservation>& contacts);

  /// Recomputes every voxel from scratch; returns how many were computed.
  std::size_t recomputeAll();

  /// The surface voxel answering for ground point (x, y, z) (docs/design.md section 5, query).
  VoxelAnswer query(double x, double y, double z) const;
  /// query() for many points at once, the answers in input order and each equal to query()'s:
  /// each point reads its own column, and the predictions (points with no voxel near their
  /// height) share their reads of the index (ColumnInference) on up to threads() threads.
  std::vector<VoxelAnswer> queryPoints(const std::vector<std::array<double, 3>>& points) const;
  /// Predictions already made are kept (PredictionMemo) until a change within their read
  /// radius: the same points asked again on an unchanged neighbourhood are answered from it, with
  /// the same answers. On by default; off, every prediction is made anew (a benchmark of their
  /// cost). Turning it off forgets what it kept.
  void setPredictionMemo(bool on);
  bool predictionMemo() const { return memo_on_; }
  /// The update keeps each surface estimate's sums (FootprintState: the footprint and the
  /// discs a support grew through) and folds the changed voxels into them instead of reading
  /// them again: the same estimates, bit for bit.
  /// On by default; off, every voxel is estimated anew (the reference, and a benchmark of the
  /// difference). Turning it off forgets what it kept.
  void setFoldChanges(bool on);
  bool foldChanges() const { return fold_on_; }
  /// The most footprints kept (131,072 by default, about 30 MB and more for grown supports):
  /// an update that would pass it keeps only those it folds into.
  void setFoldCapacity(std::size_t footprints) { footprints_.setMaxStates(footprints); }
  std::size_t foldCapacity() const { return footprints_.maxStates(); }
  /// Footprints kept, and estimates of the last update that folded changes in (of them, into
  /// a grown support) / read anew.
  struct FoldStats {
    std::size_t kept = 0, bytes = 0, folded = 0, folded_grown = 0, gathered = 0;
  };
  FoldStats foldStats() const;
  PredictionMemo::Stats predictionMemoStats() const { return memo_->stats(); }
  /// Same, refusing non-finite input and points outside the octree's range.
  Result<VoxelAnswer> queryChecked(double x, double y, double z) const;
  /// The answer of the voxel at key as every query gives it when it is a surface voxel; else
  /// not found, with the voxel's centre (a voxel that stopped being one: a change's entry).
  VoxelAnswer answerAt(const octomap::OcTreeKey& key) const;
  /// Every surface voxel of the column at (x, y), bottom up.
  std::vector<VoxelAnswer> column(double x, double y) const;
  /// Surface voxels whose centre lies in the box, in canonical order.
  std::vector<VoxelAnswer> box(const octomap::point3d& lo, const octomap::point3d& hi) const;
  /// The 2D projection for a height of interest over the surface voxels' bounds (or given ones).
  Grid2D project(double height) const;
  Grid2D project(double height, double x0, double y0, double x1, double y1) const;

  MapCounts counts() const;
  CellState cellState(const TravOcTreeNode& node) const;
  TravState state(float t, float sigma2) const { return estimator_.state(t, sigma2); }

  const TravOcTree& tree() const { return *tree_; }
  /// The tree to write directly (tests, benchmarks): forgets which leaves the fast insertion
  /// knows to be clamped free, so writes through it before the next insertion are safe. (A
  /// reference kept across insertions must be asked for again before writing.)
  TravOcTree& mutableTree();
  const VoxelIndex& index() const { return index_; }
  const RobotParams& params() const { return params_; }
  const TraversabilityEstimator& estimator() const { return estimator_; }
  double resolution() const { return tree_->getResolution(); }
  /// A voxel's centre [m], in double precision: what answers carry. (Through OctoMap's float
  /// point3d, GCC 12's vectoriser left x and y unrounded in some inlined copies and not in
  /// others, so that one answer's centre depended on the code path that made it.)
  std::array<double, 3> voxelCentre(const octomap::OcTreeKey& key) const;
  /// Incremented by every change of the map.
  uint64_t revision() const { return revision_; }
  /// Voxels whose state, t, sigma2 or flags changed in the last change (the MapUpdate set).
  const std::vector<octomap::OcTreeKey>& lastChangedVoxels() const { return last_changed_; }
  /// Diagnostic estimate of a voxel (equation (1)'s terms), for tests and `octotrav query -v`.
  VoxelEstimate explain(const octomap::OcTreeKey& key) const;
  void clear();

  /// While `log` is set, each traversability update appends its voxels and estimates to it
  /// (null: stop). For a copy of this map that must apply the same changes.
  void recordEstimatesTo(EstimateLog* log) { record_ = log; }
  /// While `log` is set, each traversability update takes its estimates from the log's next
  /// batch when that batch lists the same voxels (the log of an identical map that applied the
  /// same change), and computes them itself otherwise (null: stop).
  void replayEstimatesFrom(EstimateLog* log) { replay_ = log; }

  /// Refreshes the index from the tree for these keys (after direct edits of the tree) and
  /// recomputes what depends on them; returns the number recomputed.
  std::size_t refreshKeys(const std::vector<octomap::OcTreeKey>& keys);

 private:
  void rebuildIndex();
  /// insertScan and insertScanWorld, from the origin's check on.
  Result<ScanInsertStats> insertPoints(const ScanPoints& scan);
  void insertRaysExact(const octomap::Pointcloud& cloud, const octomap::point3d& origin,
                       std::vector<octomap::OcTreeKey>& changed);
  IndexedVoxel indexedFrom(const octomap::OcTreeKey& key, const TravOcTreeNode& node) const;
  /// Sets the index entry's surface bit from its column; returns the entry (null: none).
  IndexedVoxel* updateSurfaceBit(const octomap::OcTreeKey& key);
  /// Brings the index in step with the tree for these keys; what changed for the estimator
  /// joins pending_. `leaves` (or null: searched for) holds each key's leaf as it is now.
  void indexChanges(const std::vector<octomap::OcTreeKey>& keys,
                    const std::vector<TravOcTreeNode>* leaves = nullptr);
  // Columns whose free depth changed since the last update, as the levels [lo, hi] of the voxels
  // whose drop probe it can change.
  struct DepthChange {
    uint16_t kx, ky;
    int lo, hi;
  };
  std::size_t recomputeDirty(const std::vector<octomap::OcTreeKey>& changed,
                             const std::vector<DepthChange>& depth);
  /// The surface and local-support flags of a node as IndexedVoxel::node_bits holds them.
  static uint8_t nodeBits(const TravOcTreeNode& node);
  /// How far an estimate read [voxel edges, rounded up], and that of a support that stayed at
  /// the footprint.
  uint16_t reachOf(const VoxelEstimate& e) const;
  uint16_t footprintReach() const;
  /// The update of pending_, adding to last_changed_ (part of the change that calls it).
  std::size_t updatePending();
  /// Writes an estimate to the node and the index entry v; returns whether the answer changed.
  bool writeEstimate(IndexedVoxel* v, const VoxelEstimate& e, TreePathCursor& nodes);
  /// The same, to v's node found already (searchTreeBatch; nullptr: none).
  bool writeEstimate(IndexedVoxel* v, const VoxelEstimate& e, TravOcTreeNode* node);
  /// The two above: node_of() is called only when the node must change.
  template <typename NodeOf>
  bool writeEstimateWith(IndexedVoxel* v, const VoxelEstimate& e, NodeOf&& node_of);
  /// The one conversion from an index voxel to an answer (the answer's flags: touched, filled).
  VoxelAnswer answerFrom(const IndexedVoxel& v) const;
  /// A prediction for a column with no voxel near z, through the memo.
  VoxelAnswer predict(const octomap::OcTreeKey& key, double z) const;
  VoxelAnswer fromPrediction(const octomap::OcTreeKey& column,
                             const PredictionMemo::Prediction& p) const;
  /// The surface voxel of key's column nearest to height z within the clearance (bottom up, the
  /// first of equally near ones), or null: the voxel a point query answers with.
  const IndexedVoxel* surfaceNear(const octomap::OcTreeKey& key, double z) const;

  RobotParams params_;
  std::unique_ptr<TravOcTree> tree_;
  TraversabilityEstimator estimator_;
  VoxelIndex index_;
  DirtyCells dirty_;  // the update's cells to look at (its tiles kept from update to update)
  uint64_t revision_ = 0;
  std::vector<octomap::OcTreeKey> last_changed_;
  std::size_t last_unchanged_ = 0;                   // voxels the last refreshKeys found unchanged
  std::size_t last_footprint_ = 0, last_grown_ = 0;  // the last update's surface estimates
  uint16_t footprint_reach_ = 0;                     // reachOf() a support at the footprint
  std::vector<octomap::OcTreeKey> pending_;  // changed for the estimator, not yet recomputed
  // How deep rays have seen into each column (the estimator's observed drops), kept in step
  // with the tree's free voxels: the lowest level of each column that is known and not
  // occupied. Held apart so that the estimator's pointer to it outlives a move of the map.
  std::unique_ptr<ColumnFreeDepth> free_depth_;
  std::vector<DepthChange> pending_depth_;
  /// How many levels above a drop probe a voxel lies: the step limit in voxels, rounded down,
  /// and rounded up plus the rounding of v's height within its voxel.
  struct StepLevels {
    int lo, hi;
  };
  StepLevels stepLevels() const;
  /// Queues the voxels a change of a column's free depth may change.
  void noteDepthChange(uint16_t kx, uint16_t ky, uint16_t before, uint16_t after);
  /// A voxel became free: its column's depth may fall.
  void noteFree(const octomap::OcTreeKey& k);
  /// Space first seen free: the drop probes that may read it are queued.
  void noteFirstSeen(const octomap::OcTreeKey& k);
  /// A voxel became occupied: if it was its column's lowest free voxel, the depth rises to the
  /// next one found in the tree.
  void noteOccupied(const octomap::OcTreeKey& k);
  /// From the tree's free leaves (a loaded or rebuilt map).
  void rebuildFreeDepth();
  unsigned refresh_every_ = 1;
  unsigned pending_scans_ = 0;
  EstimateLog* record_ = nullptr;  // recordEstimatesTo
  EstimateLog* replay_ = nullptr;  // replayEstimatesFrom
  InsertionMode mode_ = InsertionMode::kFast;
  unsigned threads_ = 2;
  unsigned query_threads_ = 2;
  ScanInserter inserter_;  // the fast insertion, told of every other write to the tree
  // Filled by const queries; every change of the index tells it what it changed.
  std::unique_ptr<PredictionMemo> memo_;
  bool memo_on_ = true;
  // The footprints kept (setFoldChanges), and the index voxels changed since the last update
  // as they were then (the first record of a key is its state then; the key packed).
  FootprintStateCache footprints_;
  std::vector<std::pair<uint64_t, VoxelChange>> before_;
  bool fold_on_ = true;
  std::size_t last_folded_ = 0, last_folded_grown_ = 0, last_gathered_ = 0;
  /// Notes how the index voxel at key is before a change (absent: null).
  void noteBefore(const octomap::OcTreeKey& key, const IndexedVoxel* v);
  /// The changes since the last update, as they were and as they are (none unless needed);
  /// empties before_.
  ChangedVoxels takeChanges(bool needed);
  /// Whether updates fold changes in: on, and the estimator keeps footprints at this resolution
  /// (voxels finer than it allows note nothing and look nothing up).
  bool foldingChanges() const { return fold_on_ && estimator_.keepsFootprints(); }
  void forgetFootprints();
};

}  // namespace octotrav
