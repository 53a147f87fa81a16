#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "octree_trav/RobotParams.h"
#include "octree_trav/TraversabilityState.h"
#include "scenarios/Scene.h"

namespace octotrav::scenarios {

/// The truth for one place on the ground: a top surface of one column of the truth grid.
struct TruthCell {
  int ix = 0, iy = 0;          ///< column indices in the grid
  double x = 0, y = 0, z = 0;  ///< column centre and exact ground height [m]
  TravState state = TravState::kNonTraversable;
  float t = 1.f;  ///< equation (1) on the exact surface
  float step_m = 0.f, slope_rad = 0.f, roughness_m = 0.f;
  float support = 0.f;     ///< share of footprint columns with ground in the band
  bool blocked = false;    ///< clearance violation
  bool border = false;     ///< within one cell of a truth border (excluded from scores)
  int level = -1;          ///< index into Scene::levels; -1: in no level (not scored)
  int tops_in_column = 1;  ///< ground surfaces of this column (more than one: overlap)
};

/// Ground truth from the scene's geometry, never from a map: on a grid of the map's resolution
/// (columns centred where the octree's voxel columns are), every top surface of the solids is
/// a ground cell, and equation (1) with the clearance rule is evaluated on the exact surfaces
/// with the estimator's definitions (neighbourhood = ground within the footprint radius and the
/// height band, plane fit by eigen decomposition, step = max |dz| - d tan(s*), clearance = any
/// solid within the footprint radius between the step limit and the clearance height). One
/// rule is the truth's own: the robot must stand on ground over at least half its footprint
/// (docs/scenarios.md explains why).
class GroundTruth {
 public:
  /// Computes the cells whose columns satisfy in_scope(x, y), over the scene's bounds.
  GroundTruth(const Scene& scene, const RobotParams& robot, double resolution,
              const std::function<bool(double, double)>& in_scope);

  const std::vector<TruthCell>& cells() const { return cells_; }
  double resolution() const { return res_; }
  /// Ground heights (tops) of a column, ascending, empty outside the computed area.
  const std::vector<float>& tops(int ix, int iy) const;
  int ix0() const { return ix0_; }
  int iy0() const { return iy0_; }
  int width() const { return nx_; }
  int rows() const { return ny_; }
  std::size_t borderCells() const;

 private:
  double evaluate(TruthCell& c) const;
  int columnIndex(int ix, int iy) const;

  RobotParams p_;
  double res_;
  int ix0_ = 0, iy0_ = 0, nx_ = 0, ny_ = 0;            // grid incl. a footprint margin
  std::vector<std::vector<Eigen::Vector2f>> columns_;  // solid intervals per column
  std::vector<std::vector<float>> tops_;
  std::vector<Eigen::Vector2i> footprint_;  // column offsets within the radius
  std::vector<TruthCell> cells_;
};

}  // namespace octotrav::scenarios
