#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "octree_trav/RobotParams.h"
#include "octree_trav/TraversabilityState.h"
#include "scenarios/Scene.h"
#include "scenarios/SurfaceKind.h"

namespace octotrav::scenarios {

/// The truth for one place on the ground: a top face of one column of the truth grid.
struct TruthCell {
  int ix = 0, iy = 0;          ///< column indices in the grid
  double x = 0, y = 0, z = 0;  ///< column centre and exact ground height [m]
  TravState state = TravState::kNonTraversable;
  float t = 1.f;  ///< equation (1) on the exact surface; 1 for a drop or a blocked footprint
  float step_m = 0.f, slope_rad = 0.f, roughness_m = 0.f;
  /// Share of the footprint's columns with ground within the step limit anywhere in their
  /// square (the centre or a corner).
  float support = 0.f;
  /// Share of the footprint's columns the plane is fitted to: those reached from the cell's own
  /// column without crossing a face (the ground it stands on; a step cuts the footprint).
  float plane_share = 0.f;
  bool blocked = false;    ///< clearance violation
  bool drop = false;       ///< a footprint column's square has no ground within the step limit
  bool drop_only = false;  ///< a hazard for its drop alone (the ground it has would pass)
  bool border = false;     ///< within one cell of a truth border (excluded from scores)
  int level = -1;          ///< index into Scene::levels; -1: in no level (not scored)
  int tops_in_column = 1;  ///< ground surfaces of this column (more than one: overlap)
  SurfaceKind surface = SurfaceKind::kFloor;  ///< what the solid under it is tagged
  SurfaceKind kind = SurfaceKind::kFloor;     ///< its kind in the scores (surface or near_hazard)
  bool ground_seen = false;                   ///< a simulated ray ended on this top face
  /// A simulated ray crossed the drop of its footprint in free space, over h* below the cell.
  bool drop_seen = false;

  bool hazard() const { return state != TravState::kTraversable; }
  /// Observed by the sensor: its ground was hit, and for a hazard of its drop alone the drop
  /// was also seen through (docs/scenarios.md, "Observed").
  bool observed() const { return ground_seen && (!drop_only || drop_seen); }
};

/// Ground truth from the scene's exact geometry, with definitions of its own (it calls nothing
/// of the estimator): on a grid of the map's resolution (columns centred where the octree's
/// voxel columns are), every top face of the union of the solids is a ground cell, and the robot
/// config's footprint radius, clearance, critical values and weights are applied to the exact
/// surfaces in the footprint disc: ground within the step limit, a drop where a column's square
/// holds none (its centre and corners: the map's voxel column holds ground anywhere in it), the
/// tallest face, a least-squares plane (slope, roughness) through the ground reached from the
/// cell's column without crossing a face, clearance, equation (1).
/// docs/scenarios.md, "Ground truth", has the definitions and why.
class GroundTruth {
 public:
  /// Computes the cells whose columns satisfy in_scope(x, y), over the scene's bounds.
  GroundTruth(const Scene& scene, const RobotParams& robot, double resolution,
              const std::function<bool(double, double)>& in_scope);

  const std::vector<TruthCell>& cells() const { return cells_; }
  double resolution() const { return res_; }
  const RobotParams& robot() const { return p_; }
  /// Ground heights (tops) of a column, ascending, empty outside the computed area.
  const std::vector<float>& tops(int ix, int iy) const;
  int ix0() const { return ix0_; }
  int iy0() const { return iy0_; }
  int width() const { return nx_; }
  int rows() const { return ny_; }
  std::size_t borderCells() const;

  /// The column index of grid column (ix, iy), -1 outside the grid.
  int columnIndex(int ix, int iy) const;
  /// The cells of a column (by column index), ascending in height: [first, first + count).
  std::size_t firstCell(int column) const { return cell_begin_[column]; }
  std::size_t cellCount(int column) const { return cell_begin_[column + 1] - cell_begin_[column]; }
  /// The footprint columns of a drop-only cell where there is no ground (column indices).
  const int* dropColumnsBegin(std::size_t cell) const;
  const int* dropColumnsEnd(std::size_t cell) const;

  /// Observation marks, set by the simulated sensor's rays (TruthObserver).
  void markGroundSeen(std::size_t cell) { cells_[cell].ground_seen = true; }
  void markDropSeen(std::size_t cell) { cells_[cell].drop_seen = true; }

 private:
  void evaluate(TruthCell& c, std::vector<int>& drop_columns) const;

  RobotParams p_;
  double res_;
  int ix0_ = 0, iy0_ = 0, nx_ = 0, ny_ = 0;            // grid incl. a footprint margin
  std::vector<std::vector<Eigen::Vector2f>> columns_;  // solid intervals per column
  std::vector<std::vector<float>> tops_;               // at the column centre
  std::vector<std::vector<float>> square_tops_;        // at the centre and the four corners
  std::vector<Eigen::Vector2i> footprint_;             // column offsets within the radius
  std::vector<TruthCell> cells_;
  std::vector<std::size_t> cell_begin_;  // per column, its first cell; one past the end last
  std::vector<int> drop_columns_;        // of the drop-only cells, flat
  std::vector<uint32_t> drop_begin_;     // per cell into drop_columns_; one past the end last
};

}  // namespace octotrav::scenarios
