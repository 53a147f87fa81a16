#pragma once

#include <array>
#include <vector>

#include <cmath>
#include <limits>

#include "octree_trav/ColumnFace.h"
#include "octree_trav/FootprintState.h"
#include "octree_trav/PlaneFit.h"
#include "octree_trav/RobotParams.h"
#include "octree_trav/TravOcTreeNode.h"
#include "octree_trav/TraversabilityState.h"
#include "octree_trav/VoxelAnswer.h"
#include "octree_trav/VoxelIndex.h"

namespace octotrav {

class ChangedVoxels;
class ColumnFreeDepth;
class TravOcTree;

/// What the estimator found for one voxel, with the terms of equation (1) for diagnostics.
struct VoxelEstimate {
  static constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  bool surface = false;      ///< occupied, voxel above not occupied
  float t = kNaN;            ///< score in [0, 1]; NaN when nothing is known
  float sigma2 = kNaN;       ///< variance of t
  float step_m = kNaN;       ///< h
  float slope_rad = kNaN;    ///< s
  float roughness_m = kNaN;  ///< r
  bool blocked = false;      ///< clearance or footprint violation
  bool degenerate = true;    ///< no plane could be fitted (too few voxels, or on a line)
  int missing_sectors = 8;   ///< footprint sectors (of 8) with no observation
  float support_radius_m = 0.f;
  int support_voxels = 0;
  float support_weight = 0.f;  ///< sum of kernel weights W of the variance
};

/// Computes the traversability of a voxel from the occupied voxels around it (the index),
/// exactly as docs/traversability.md states: neighbourhood in a height band, plane by eigen
/// decomposition, equation (1), clearance and footprint, sigma2 by Bayesian generalized kernel
/// inference with the sparse kernel, and the tactile observations fused in.
///
/// The estimate of voxel v reads only index voxels with column distance <= readRadiusVoxels()
/// and kz in [v.kz - downKeys(), v.kz + upKeys()]: the incremental update relies on this.
class TraversabilityEstimator {
 public:
  /// @throws std::invalid_argument when params do not validate
  TraversabilityEstimator(const RobotParams& params, double resolution);

  VoxelEstimate estimate(const VoxelIndex& index, const IndexedVoxel& v) const;
  /// The same, and what its gathers held (the footprint and the discs the support grew
  /// through), so that estimateFolding() can start from it (keep->valid).
  VoxelEstimate estimate(const VoxelIndex& index, const IndexedVoxel& v,
                         FootprintState* keep) const;
  /// The estimate of v from its gathers as `state` held them before `changes` (every voxel
  /// changed since, as it was and as it is), with those changes folded in: the same result as
  /// estimate(), without reading the footprint or the discs again. Where a change cannot be
  /// folded in (v's own height or surface bit, the voxel that gave the step, a support that now
  /// grows past the discs kept) v is estimated anew.
  /// `state` is brought up to date. `how` (if given) says whether the changes were folded in,
  /// into a footprint or into a grown support, or the estimate was made anew.
  enum class Folded { kAnew, kFootprint, kGrown };
  VoxelEstimate estimateFolding(const VoxelIndex& index, const IndexedVoxel& v,
                                FootprintState& state, const ChangedVoxels& changes,
                                Folded* how = nullptr) const;

  /// Prediction for a column that holds no surface voxel near z_hint (the ground between two
  /// LiDAR rings): Bayesian generalized kernel inference from the surface voxels around it,
  /// answered only when they surround the column (at most one of 8 sectors empty). The answer's
  /// key is the predicted ground voxel; found is false when nothing surrounds the column.
  VoxelAnswer infer(const VoxelIndex& index, const octomap::OcTreeKey& column_key, double z_hint,
                    double resolution) const;

  /// The faces of column (kx, ky) as the index holds them (bottom up), appended to out: for
  /// estimateFolding(), through ChangedVoxels::findColumnFaces().
  void columnFaces(const VoxelIndex& index, int kx, int ky, std::vector<ColumnFace>& out) const;

  /// Surface test on the index: the voxel faces up (not seen from below only) and no occupied
  /// voxel lies directly above it.
  static bool isSurface(const VoxelIndex& index, const octomap::OcTreeKey& k) {
    const IndexedVoxel* v = index.find(k);
    if (v && (v->flags & kFlagSeenFromBelow)) return false;
    if (k[2] == 65535) return true;
    return !index.contains(octomap::OcTreeKey(k[0], k[1], static_cast<uint16_t>(k[2] + 1)));
  }

  /// Where rays have been seen in each column, and the tree whose free voxels they are (the
  /// map's), for observed drops: a footprint column with no voxel, known free both at v's level
  /// and just below v's step limit (a ray passed where ground within the step would be, and
  /// none lies over it at v's level: not an overhang). Null: no drop is ever seen.
  void setFreeSpace(const ColumnFreeDepth* free_depth, const TravOcTree* tree) {
    free_depth_ = free_depth;
    free_tree_ = tree;
  }
  /// The level a ray must have crossed in an empty footprint column of v for a drop: the voxel
  /// just below v's step limit.
  int dropProbeLevel(const IndexedVoxel& v) const;

  /// Whether estimate() keeps footprints for estimateFolding(): the footprint's square fits
  /// FootprintState's face columns (512; a 0.35 m footprint down to 0.035 m voxels) and the
  /// band's levels a 64-bit mask.
  bool keepsFootprints() const { return fold_ok_; }
  double readRadiusVoxels() const { return rmax_vox_; }
  /// The squared column distance [voxel edges^2] an estimate whose support stayed at the
  /// footprint reads to: columns with dx^2 + dy^2 <= footprintDiscD2().
  int footprintDiscD2() const { return disc_d2_.front(); }
  int downKeys() const { return down_k_; }
  int upKeys() const { return up_k_; }
  const RobotParams& params() const { return p_; }

  /// States of docs/design.md section 2 from t and sigma2.
  TravState state(float t, float sigma2) const;

 private:
  /// The step shown by a vertical face in the footprint that rises from the voxel's own level,
  /// less the rise the fitted slope gives across one column.
  /// The footprint as the estimate's first gather saw it: per column (offset + radius, row
  /// major) the occupied levels kz - band .. kz + band as bits, and the surface voxels that lie
  /// above v's own height within the band (in canonical order).
  struct FootprintColumns {
    std::vector<uint64_t> masks;
    std::vector<const IndexedVoxel*> tops;
  };
  struct Scratch;  // per-thread buffers of estimate()
  static Scratch& scratchOfThisThread();
  static std::vector<uint8_t>& dropScratch();
  /// The rising-face rule: a face in a footprint column (a top with a stack under it) shows a
  /// step. kNoFace: none.
  static constexpr double kNoFace = -std::numeric_limits<double>::infinity();
  struct FaceRise {
    double rise = kNoFace;  // the largest rise, top less foot
    int at = -1;            // its column (offset, row major over the footprint's square)
  };
  /// The rise of the face under top u whose stack starts at low (kNoFace: none for v).
  double faceRise(const IndexedVoxel& v, const IndexedVoxel& u, const IndexedVoxel& low) const;
  /// The step a rise shows on ground of the given slope.
  double faceStep(double rise, double slope) const;
  /// From the tops and masks of the first gather (marking the face columns in st).
  FaceRise faceRiseOfTops(const IndexedVoxel& v, const FootprintColumns& foot,
                          FootprintState* st) const;
  /// From a column's faces (columnFaces()): the same as columnRise() of that column.
  double riseOfFaces(const IndexedVoxel& v, const ColumnFace* first, const ColumnFace* last) const;
  /// From the index: one footprint column, the columns marked, every footprint column.
  double columnRise(const VoxelIndex& index, const IndexedVoxel& v, int at) const;
  FaceRise faceRiseOfColumns(const VoxelIndex& index, const IndexedVoxel& v,
                             const uint64_t* face_columns) const;
  FaceRise faceRiseOfFootprint(const VoxelIndex& index, const IndexedVoxel& v) const;

  RobotParams p_;
  double res_;
  double radius_vox_;  // footprint radius in voxel edges
  double rmax_vox_;    // largest support radius in voxel edges
  // Per growth level (0: the footprint): the support radius [m], the disc's squared radius
  // [voxel edges^2] and the kernel in 2^-16 by squared distance (0 where the kernel is 0).
  std::vector<double> radii_;
  std::vector<int> disc_d2_;
  std::vector<std::vector<int64_t>> kernel_q_;
  /// tan of the allowance slopes of FootprintState::h_geom: s* k / (kStepAllowances - 1).
  std::array<double, FootprintState::kStepAllowances> tan_allowance_{};
  /// A footprint column's constants for the first gather, by offset (row major, the square of
  /// half side isqrt(discD2(radius_vox_))).
  struct FootColumn {
    double k0;     // kernel at the first support radius
    int64_t k0_q;  // the same in 2^-16 (the plane's exact sums)
    float dx, dy;  // offset [m]
    float d;       // horizontal distance [m]
    int ix, iy;    // offset [voxel edges]
    int sector;    // of 8, -1 for the voxel's own column
  };
  /// The first gather's constants for one voxel v.
  struct FootRules {
    double zs, band, clearance, h_crit, inv_q;
    double drop;  // depth below the voxel to which lower ground is read (a drop) [m]
    int vkz, kz_band_hi, n_sat;
  };
  /// How one voxel of a footprint column weighs in v's footprint.
  struct FootPart {
    bool top = false, seen = false, obstacle = false, plane = false;
    bool ground = false;  // a surface voxel within the band or lower, to the drop depth
    int side = 0;         // a plane voxel more than the level tolerance above (1) or below (-1) v
    int64_t w = 0;        // plane weight: k0 in 2^-16 times the endpoint count
    int64_t qz = 0;       // height above v [res / 16]
    double adz = 0.0;     // |dz|, for the geometric step
  };
  /// The support an estimate ended with.
  struct Support {
    double radius_m = 0.0;
    int voxels = 0;
    double weight = 0.0;
    int missing = 8;
    double coverage_missing = 8.0;  // missing sectors, or the empty rim arc if longer [eighths]
  };
  FootRules rulesFor(const IndexedVoxel& v) const;
  static FootPart footPart(const FootColumn& fc, const IndexedVoxel& u, const FootRules& r);
  static void addPart(FootprintState& s, const FootColumn& fc, const FootPart& p, int sign);
  /// How one voxel weighs in the disc of a grown support: whether it is seen, and the plane
  /// voxel it is (count 0: none).
  struct DiscPart {
    bool seen = false;
    bool ground = false;  // a surface voxel within the band or lower, to the drop depth
    int n_eff = 0;        // endpoint count, saturated (0: no plane voxel)
    int64_t qz = 0;       // height above v [res / 16]
  };
  static DiscPart discPart(const IndexedVoxel& u, const FootRules& r);
  /// The sectors of 8 without a voxel, from the mask of those with one.
  static int missingSectors(uint8_t covered);
  PlaneFitAccumulator accumulatorOf(const PlaneMoments& m) const;
  /// Whether the support ends at `level` (0: the footprint) with that disc's sums and sectors
  /// missing so far, and its plane when it does: estimate()'s decision after each gather. A
  /// sparse support (fewer voxels than a quarter of the disc's columns: rings, not a surface)
  /// with two or more unobserved sectors grows whatever its plane; otherwise it grows only when
  /// it cannot fit a plane; the largest disc ends it.
  bool endsAt(std::size_t level, int missing, const PlaneMoments& m, PlaneFit& fit, bool& ok) const;
  /// The estimate of a support that ended at `level` (0: the footprint).
  VoxelEstimate finishAt(const VoxelIndex& index, const IndexedVoxel& v, const PlaneFit& fit,
                         bool ok, std::size_t level, const PlaneMoments& m, uint8_t covered,
                         const FootprintState& st) const;
  /// The footprint's sectors holding an observed drop: a column with no voxel within the read
  /// range (FootprintState::occupied_columns, or the index where the state cannot hold them)
  /// where a ray was seen below v's step limit.
  uint8_t dropSectors(const VoxelIndex& index, const IndexedVoxel& v,
                      const FootprintState& st) const;
  /// The mask of sectors with at least one voxel (bit k: sector k).
  static uint8_t coveredSectors(const int32_t (&seen)[8]);
  /// The longest arc of the footprint's rim without a voxel, in eighths of the rim (0 when the
  /// ground goes on beyond it, a gap between rings); whether it looked beyond the footprint.
  struct RimCoverage {
    double missing = 0.0;
    bool looked = false;
  };
  RimCoverage emptyRim(const VoxelIndex& index, const IndexedVoxel& v,
                       const FootprintState& st) const;
  VoxelEstimate finishWith(const IndexedVoxel& v, const PlaneFit& fit, bool ok, const Support& s,
                           bool blocked, double h_geom, double face_rise) const;
  /// The footprint's geometric steps (FootprintState::h_geom) with one more ground voxel |dz|
  /// above or below v at distance d [m]; whether taking it away again would lower one.
  void raiseSteps(FootprintState& st, double adz, double d) const;
  bool attainsStep(const FootprintState& st, double adz, double d) const;
  /// The geometric step on ground of the given slope: the jump less what that slope (at most
  /// s*) allows over the distance, from the two allowance slopes around it.
  double stepOnSlope(const FootprintState& st, double slope) const;
  /// The plane of the ground at v's own level in its footprint: of the planes of the footprint's
  /// ground at and below v's level and at and above it, the less steep one that fits (either,
  /// or `full` when neither does). A kerb or a step in the footprint is the step's to score, not
  /// the slope's: fitted across one, a plane leans 20-35 degrees.
  PlaneFit levelPlane(const FootprintState& st, const PlaneFit& full) const;
  bool fits(const PlaneMoments& m, PlaneFit& fit) const;
  static void setFaceColumn(FootprintState& s, std::size_t at, bool on);
  /// Whether a footprint column's voxels [first, last) (bottom up, within the read range) show
  /// the LiDAR seeing through what lies at v's level: a surface voxel more than the step limit
  /// below v (to the drop depth) under an occupied voxel, right above its gap, that was seen from
  /// above and lies no higher than the step limit over v. Vegetation, a mesh, a heap of loose
  /// branches: what v stands on is not solid ground. An overhang's lowest voxel (a table's
  /// underside) is seen from below, and a deck's ground lies deeper than the drop depth.
  static bool seenThrough(const FootRules& r, const IndexedVoxel* first, const IndexedVoxel* last);
  static void setSeenThrough(FootprintState& s, std::size_t at, bool on);
  static void setOccupiedColumn(FootprintState& s, std::size_t at, bool on);
  std::vector<FootColumn> foot_table_;
  std::vector<uint16_t> rim_;  // the footprint's outermost columns (foot_table_), by angle
  std::vector<double> rim_angle_;
  uint64_t foot_mask_[FootprintState::kFaceWords] = {};  // footprint columns but v's, as bits
  uint64_t rim_mask_[FootprintState::kFaceWords] = {};   // the rim's columns, as bits
  double foot_disc_vox_ = 0;                             // radius of the first gather [voxel edges]
  double r_first_ = 0;                                   // the same [m]
  double weight_unit_ = 0;  // a plane weight of 1 in the exact sums: 2^-16 / n_sat
  bool fold_ok_ = false;  // footprints can be kept (the square fits face_columns, the band a mask)
  const ColumnFreeDepth* free_depth_ = nullptr;
  const TravOcTree* free_tree_ = nullptr;
  int band_k_;  // keys above or below a voxel that can hold neighbours
  int down_k_;  // keys below a voxel that are read (neighbours, and drops)
  int up_k_;    // keys above a voxel that are read (band, clearance, surface bits)
};

}  // namespace octotrav
