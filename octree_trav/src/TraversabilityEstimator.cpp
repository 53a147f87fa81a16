#include "octree_trav/TraversabilityEstimator.h"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "octree_trav/ChangedVoxels.h"
#include "octree_trav/ColumnFreeDepth.h"
#include "octree_trav/ColumnInference.h"
#include "octree_trav/PlaneFit.h"
#include "octree_trav/Sector.h"
#include "octree_trav/SparseKernel.h"
#include "octree_trav/TravOcTree.h"
#include "octree_trav/TreePathCursor.h"

namespace octotrav {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kWellConditioned = 0.04;  // middle/largest eigenvalue: area, not a LiDAR ring
// Heights within this of the voxel's own are its level: above the range noise of the voxels'
// endpoint means, below a kerb.
constexpr double kLevelTolerance = 0.03;

struct Neighbour {
  int16_t ix, iy;  // offset [voxel edges]
  int32_t d2;      // squared horizontal distance [voxel edges^2]
  int32_t n_eff;   // endpoint count, saturated
  int64_t qz;      // height above the voxel [res / 16]
};
}  // namespace

struct TraversabilityEstimator::Scratch {
  std::vector<uint8_t> drops;
  std::vector<Neighbour> nbrs;
  FootprintColumns foot;
  std::vector<FootprintState::Level> levels;
};

// Not inlined: inlined, the compiler may recompute the thread_local's address (a call into the
// dynamic loader) at every use in the gather loop instead of keeping it.
__attribute__((noinline)) TraversabilityEstimator::Scratch&
TraversabilityEstimator::scratchOfThisThread() {
  thread_local Scratch s;
  return s;
}

TraversabilityEstimator::TraversabilityEstimator(const RobotParams& params, double resolution)
    : p_(params), res_(resolution) {
  Status st = params.validate();
  if (!st) throw std::invalid_argument(st.message());
  if (!(resolution > 0.0)) throw std::invalid_argument("TraversabilityEstimator: resolution <= 0");
  radius_vox_ = p_.footprint_radius_m / res_;
  for (int k = 0; k < FootprintState::kStepAllowances; ++k) {
    tan_allowance_[k] = std::tan(p_.slope_critical_rad * k / (FootprintState::kStepAllowances - 1));
  }
  rmax_vox_ = std::max(p_.support_radius_max_m, p_.footprint_radius_m) / res_;
  band_k_ = static_cast<int>(std::ceil(p_.neighbour_band_m / res_)) + 1;
  // Below the voxel an estimate reads as deep as it reads high: lower ground in the footprint,
  // to the clearance, is a drop (an observed one, a hazard), not nothing.
  down_k_ =
      static_cast<int>(std::ceil(std::max(p_.neighbour_band_m, p_.clearance_height_m) / res_)) + 1;
  up_k_ = std::max(static_cast<int>(std::ceil(p_.clearance_height_m / res_)) + 1, band_k_ + 1);
  // The radii estimate() grows through: the footprint, doubled up to the largest support. The
  // kernel in 2^-16, for exact sums; a positive weight stays positive.
  const double r_max = rmax_vox_ * res_;
  for (double r = std::min(p_.footprint_radius_m, r_max);; r = std::min(2.0 * r, r_max)) {
    const int d2_max = VoxelIndex::discD2(r / res_);
    std::vector<int64_t> table(static_cast<std::size_t>(d2_max) + 1);
    for (std::size_t d2 = 0; d2 < table.size(); ++d2) {
      const float d = static_cast<float>(std::sqrt(static_cast<double>(d2)) * res_);
      const double k = sparseKernel(d, r + 0.5 * res_);
      table[d2] = k > 0.0 ? std::max<int64_t>(1, std::llround(k * 65536.0)) : 0;
    }
    radii_.push_back(r);
    disc_d2_.push_back(d2_max);
    kernel_q_.push_back(std::move(table));
    if (r >= r_max - 1e-9) break;
  }
  // The footprint's columns, as the first gather needs them: the same values it would compute.
  const double r_first = std::min(p_.footprint_radius_m, r_max);
  foot_disc_vox_ = r_first / res_;
  r_first_ = r_first;
  weight_unit_ = 1.0 / (65536.0 * std::max(1, p_.saturation_points));
  const int foot_r = VoxelIndex::isqrt(VoxelIndex::discD2(radius_vox_));
  // Footprints are kept where the face columns fit the state and the gather's masks hold the
  // band's levels.
  fold_ok_ = (2 * foot_r + 1) * (2 * foot_r + 1) <= 64 * FootprintState::kFaceWords &&
             down_k_ + band_k_ + 1 <= 64;
  foot_table_.clear();
  for (int dy = -foot_r; dy <= foot_r; ++dy) {
    for (int dx = -foot_r; dx <= foot_r; ++dx) {
      const int d2 = dx * dx + dy * dy;
      FootColumn c;
      c.dx = static_cast<float>(dx * res_);
      c.dy = static_cast<float>(dy * res_);
      c.d = static_cast<float>(std::sqrt(static_cast<double>(d2)) * res_);
      c.k0 = sparseKernel(c.d, r_first + 0.5 * res_);
      c.sector = d2 == 0 ? -1 : sectorOf(dx, dy);
      c.k0_q = c.k0 > 0.0 ? std::max<int64_t>(1, std::llround(c.k0 * 65536.0)) : 0;
      c.ix = dx;
      c.iy = dy;
      foot_table_.push_back(c);
    }
  }
  // The footprint's columns other than the voxel's own, as bits (where the state holds them).
  for (std::size_t at = 0; at < foot_table_.size() && at < 64 * FootprintState::kFaceWords; ++at) {
    const FootColumn& c = foot_table_[at];
    if (c.sector >= 0 && c.ix * c.ix + c.iy * c.iy <= VoxelIndex::discD2(radius_vox_)) {
      foot_mask_[at >> 6] |= uint64_t{1} << (at & 63);
    }
  }
  // The footprint's rim, the columns of its outermost ring, by angle around the voxel.
  const int d2_foot = VoxelIndex::discD2(radius_vox_);
  const double rim_inner = std::max(0.0, radius_vox_ - 1.0);
  std::vector<std::pair<double, uint16_t>> rim;
  for (std::size_t at = 0; at < foot_table_.size(); ++at) {
    const FootColumn& c = foot_table_[at];
    const int d2 = c.ix * c.ix + c.iy * c.iy;
    if (d2 > d2_foot || d2 <= rim_inner * rim_inner) continue;
    rim.emplace_back(std::atan2(static_cast<double>(c.iy), static_cast<double>(c.ix)),
                     static_cast<uint16_t>(at));
  }
  std::sort(rim.begin(), rim.end());
  for (const auto& r : rim) {
    rim_.push_back(r.second);
    rim_angle_.push_back(r.first);
    if (r.second < 64 * FootprintState::kFaceWords) {
      rim_mask_[r.second >> 6] |= uint64_t{1} << (r.second & 63);
    }
  }
}

std::vector<uint8_t>& TraversabilityEstimator::dropScratch() { return scratchOfThisThread().drops; }

TravState TraversabilityEstimator::state(float t, float sigma2) const {
  if (std::isnan(t) || std::isnan(sigma2) || sigma2 >= p_.sigma2_threshold) {
    return TravState::kUnknown;
  }
  return t < p_.t_threshold ? TravState::kTraversable : TravState::kNonTraversable;
}

inline TraversabilityEstimator::DiscPart TraversabilityEstimator::discPart(const IndexedVoxel& u,
                                                                           const FootRules& r) {
  DiscPart p;
  const double dz = static_cast<double>(u.z) - r.zs;
  p.seen = dz >= -r.drop && dz <= r.clearance;
  p.ground = u.surface() && dz >= -r.drop && dz <= r.band;
  if (p.ground && dz >= -r.band) {
    // Bayesian generalized kernel inference: each supporting voxel is a pseudo-observation of
    // weight k(d) * min(n, n_sat) / n_sat; the same weights fit the plane.
    p.n_eff = (u.flags & kFlagFilled) ? r.n_sat : std::min<int>(u.n, r.n_sat);
    // Heights are multiples of res / 16 above their voxel's floor: the difference is one too.
    const double q = dz * r.inv_q;
    p.qz = static_cast<int64_t>(q < 0.0 ? q - 0.5 : q + 0.5);
  }
  return p;
}

inline TraversabilityEstimator::FootPart TraversabilityEstimator::footPart(const FootColumn& fc,
                                                                           const IndexedVoxel& u,
                                                                           const FootRules& r) {
  // A disc's part (footprint's are the first disc's), and what only the footprint reads.
  const DiscPart d = discPart(u, r);
  FootPart p;
  const double dz = static_cast<double>(u.z) - r.zs;
  p.top = u.kz <= r.kz_band_hi && u.kz >= r.vkz && fc.sector >= 0 && u.surface() && dz > 0.0 &&
          dz <= r.band;
  p.seen = fc.sector >= 0 && d.seen;
  p.obstacle = dz > r.h_crit && dz <= r.clearance;
  if (d.ground) {
    // The geometric step: ground within the band, and lower ground (a drop) to the clearance.
    p.ground = true;
    p.adz = std::abs(static_cast<double>(static_cast<float>(dz)));
  }
  if (d.n_eff > 0) {
    p.plane = true;
    p.w = fc.k0_q * d.n_eff;
    p.qz = d.qz;
    p.side = dz > kLevelTolerance ? 1 : (dz < -kLevelTolerance ? -1 : 0);
  }
  return p;
}

inline void TraversabilityEstimator::addPart(FootprintState& s, const FootColumn& fc,
                                             const FootPart& p, int sign) {
  if (p.seen) s.seen[fc.sector] += sign;
  s.obstacles += p.obstacle ? sign : 0;
  if (p.plane && p.w > 0) {
    s.plane.add(p.w, fc.ix, fc.iy, p.qz, sign);
    if (p.side > 0) s.above.add(p.w, fc.ix, fc.iy, p.qz, sign);
    if (p.side < 0) s.below.add(p.w, fc.ix, fc.iy, p.qz, sign);
  }
}

TraversabilityEstimator::FootRules TraversabilityEstimator::rulesFor(const IndexedVoxel& v) const {
  FootRules r;
  r.zs = v.z;
  r.band = p_.neighbour_band_m;
  r.clearance = p_.clearance_height_m;
  r.h_crit = p_.step_critical_m;
  r.inv_q = 16.0 / res_;
  r.vkz = v.kz;
  r.kz_band_hi = static_cast<int>(v.kz) + band_k_;
  r.n_sat = std::max(1, p_.saturation_points);
  r.drop = std::max(p_.neighbour_band_m, p_.clearance_height_m);
  return r;
}

bool TraversabilityEstimator::endsAt(std::size_t level, int missing, const PlaneMoments& m,
                                     PlaneFit& fit, bool& ok) const {
  const bool last = level + 1 >= radii_.size();
  const double r_vox = radii_[level] / res_;
  ok = false;
  if (!last && missing > 1 && m.count < 0.25 * kPi * r_vox * r_vox) return false;
  ok = fits(m, fit);
  return ok || last;
}

bool TraversabilityEstimator::fits(const PlaneMoments& m, PlaneFit& fit) const {
  return m.count >= p_.min_support_voxels && accumulatorOf(m).solve(fit) &&
         fit.wellConditioned(kWellConditioned);
}

PlaneFit TraversabilityEstimator::levelPlane(const FootprintState& st, const PlaneFit& full) const {
  // One plane within the level's tolerance is the ground's: a ramp's voxels, whose heights
  // zigzag about its plane by a voxel's rounding, are not cut into halves (which would flatten
  // it by the selection).
  if ((st.above.count == 0 && st.below.count == 0) || full.roughness() <= 0.5 * kLevelTolerance)
    return full;
  PlaneFit low, high;
  const bool low_ok =
      st.above.count == 0 ? (low = full, true) : fits(st.plane.without(st.above), low);
  const bool high_ok =
      st.below.count == 0 ? (high = full, true) : fits(st.plane.without(st.below), high);
  if (low_ok && (!high_ok || low.slope() <= high.slope())) return low;
  return high_ok ? high : full;
}

TraversabilityEstimator::RimCoverage TraversabilityEstimator::emptyRim(
    const VoxelIndex& index, const IndexedVoxel& v, const FootprintState& st) const {
  // The longest run of rim columns with no voxel in the read range, as a share of the rim in
  // eighths: the edge of the seen ground crossing the footprint leaves its far side's rim empty
  // in one arc. That part of the footprint is not seen, whatever the sectors' other voxels say.
  RimCoverage out;
  const std::size_t n = rim_.size();
  if (n == 0) return out;
  if (fold_ok_) {
    // Most rims hold a voxel in every column: one test of the bits.
    uint64_t empty_rim = 0;
    for (int w = 0; w < FootprintState::kFaceWords; ++w) {
      empty_rim |= rim_mask_[w] & ~st.occupied_columns[w];
    }
    if (empty_rim == 0) return out;
  }
  const int kz_lo = static_cast<int>(v.kz) - down_k_, kz_hi = static_cast<int>(v.kz) + up_k_;
  const auto empty = [&](std::size_t i) {
    const std::size_t at = rim_[i % n];
    if (fold_ok_) return !(st.occupied_columns[at >> 6] >> (at & 63) & 1u);
    const FootColumn& fc = foot_table_[at];
    const IndexedVoxel *first, *last;
    index.columnVoxels(v.kx + fc.ix, v.ky + fc.iy, kz_lo, kz_hi, first, last);
    return first == last;
  };
  std::size_t start = 0;
  while (start < n && empty(start)) ++start;
  if (start == n) {
    out.missing = 8.0;  // nothing on the rim
    return out;
  }
  std::size_t longest = 0, run = 0, end = 0;
  for (std::size_t i = start + 1; i <= start + n; ++i) {
    if (empty(i)) {
      if (++run > longest) {
        longest = run;
        end = i;
      }
    } else {
      run = 0;
    }
  }
  out.missing = 8.0 * static_cast<double>(longest) / static_cast<double>(n);
  if (out.missing <= 1.0) return out;  // within what the coverage rule allows anyway
  // A gap between two LiDAR rings crosses the footprint just as an edge does (its far ring lies
  // beyond the rim); the ground beyond tells them apart. Out to twice the footprint radius,
  // along the arc's middle and its quarters, ground near v's level means the ground goes on.
  out.looked = true;
  const double a0 = rim_angle_[(end + 1 - longest) % n];
  double a1 = rim_angle_[end % n];
  if (a1 < a0) a1 += 2.0 * kPi;
  const int kz_band_lo = static_cast<int>(v.kz) - band_k_;
  const int kz_band_hi = static_cast<int>(v.kz) + band_k_;
  for (double f : {0.5, 0.25, 0.75}) {
    const double a = a0 + f * (a1 - a0);
    for (double d = radius_vox_ + 1.0; d <= 2.0 * radius_vox_ + 1e-9; d += 1.0) {
      const int kx = v.kx + static_cast<int>(std::lround(d * std::cos(a)));
      const int ky = v.ky + static_cast<int>(std::lround(d * std::sin(a)));
      const IndexedVoxel *first, *last;
      index.columnVoxels(kx, ky, kz_band_lo, kz_band_hi, first, last);
      for (const IndexedVoxel* p = first; p != last; ++p) {
        if (std::abs(static_cast<double>(p->z) - static_cast<double>(v.z)) <= p_.neighbour_band_m) {
          out.missing = 0.0;
          return out;
        }
      }
    }
  }
  return out;
}

uint8_t TraversabilityEstimator::coveredSectors(const int32_t (&seen)[8]) {
  uint8_t m = 0;
  for (int k = 0; k < 8; ++k) m |= seen[k] > 0 ? uint8_t(1u << k) : 0;
  return m;
}

int TraversabilityEstimator::dropProbeLevel(const IndexedVoxel& v) const {
  // The voxel whose top lies at or below v's height less the step limit (key 32768's floor is
  // at 0): ground within the step would have stopped a ray from above before it.
  return static_cast<int>(std::floor((static_cast<double>(v.z) - p_.step_critical_m) / res_)) +
         32768 - 1;
}

uint8_t TraversabilityEstimator::dropSectors(const VoxelIndex& index, const IndexedVoxel& v,
                                             const FootprintState& st) const {
  if (!free_depth_ || !free_tree_) return 0;
  const int probe = dropProbeLevel(v);
  if (probe < 0) return 0;
  // The three look-ups of a column share most of their path from the root.
  TreePathCursor cursor(*free_tree_);
  const auto known_free = [&](int kx, int ky, int kz) {
    const TravOcTreeNode* n = cursor.search(octomap::OcTreeKey(
        static_cast<uint16_t>(kx), static_cast<uint16_t>(ky), static_cast<uint16_t>(kz)));
    return n && !free_tree_->isNodeOccupied(n);
  };
  const int kz_lo = static_cast<int>(v.kz) - down_k_, kz_hi = static_cast<int>(v.kz) + up_k_;
  const int foot_w = 2 * VoxelIndex::isqrt(disc_d2_[0]) + 1;
  // The footprint's columns where a drop was seen: empty in the read range, their free depth
  // below v's step limit (one look-up), then the tree free there and at v's own two levels (a
  // ray passed where ground within the step would be, and nothing lies over it at v's level: no
  // overhang, no thin slab v is part of). Most footprints have few empty columns: only those
  // are looked at.
  std::vector<uint8_t>& seen = dropScratch();
  bool any = false;
  const auto probeColumn = [&](std::size_t at) {
    const FootColumn& fc = foot_table_[at];
    const int kx = v.kx + fc.ix, ky = v.ky + fc.iy;
    if (free_depth_->lowest(kx, ky) > probe) return;
    if (!known_free(kx, ky, probe) || !known_free(kx, ky, v.kz) || !known_free(kx, ky, v.kz - 1)) {
      return;
    }
    if (!any) seen.assign(foot_table_.size(), 0);
    seen[at] = 1;
    any = true;
  };
  if (fold_ok_) {
    for (int w = 0; w < FootprintState::kFaceWords; ++w) {
      for (uint64_t bits = foot_mask_[w] & ~st.occupied_columns[w]; bits; bits &= bits - 1) {
        probeColumn(64 * static_cast<std::size_t>(w) + __builtin_ctzll(bits));
      }
    }
  } else {
    for (std::size_t at = 0; at < foot_table_.size(); ++at) {
      const FootColumn& fc = foot_table_[at];
      if (fc.sector < 0 || fc.ix * fc.ix + fc.iy * fc.iy > disc_d2_[0]) continue;
      const IndexedVoxel *first, *last;
      index.columnVoxels(v.kx + fc.ix, v.ky + fc.iy, kz_lo, kz_hi, first, last);
      if (first == last) probeColumn(at);
    }
  }
  if (!any) return 0;
  // A drop is an area, not a voxel: a column counts with a drop next to it (4-neighbours).
  // Rays that graze a slab a voxel thin, seen from both sides, free a lone voxel of it here and
  // there (range noise along a shallow ray); a real edge leaves a band of columns beyond it.
  uint8_t drops = 0;
  for (std::size_t at = 0; at < foot_table_.size(); ++at) {
    if (!seen[at]) continue;
    const int ix = static_cast<int>(at) % foot_w, iy = static_cast<int>(at) / foot_w;
    const bool neighbour = (ix > 0 && seen[at - 1]) || (ix + 1 < foot_w && seen[at + 1]) ||
                           (iy > 0 && seen[at - foot_w]) || (iy + 1 < foot_w && seen[at + foot_w]);
    if (neighbour) drops = static_cast<uint8_t>(drops | (1u << foot_table_[at].sector));
  }
  return drops;
}

int TraversabilityEstimator::missingSectors(uint8_t covered) {
  return 8 - __builtin_popcount(covered);
}

PlaneFitAccumulator TraversabilityEstimator::accumulatorOf(const PlaneMoments& s) const {
  const double x = res_, z = res_ / 16.0;
  const double w = weight_unit_;
  Eigen::Vector3d s1(static_cast<double>(s.sx) * x, static_cast<double>(s.sy) * x,
                     static_cast<double>(s.sz) * z);
  Eigen::Matrix3d s2 = Eigen::Matrix3d::Zero();
  s2(0, 0) = static_cast<double>(s.sxx) * x * x;
  s2(0, 1) = static_cast<double>(s.sxy) * x * x;
  s2(0, 2) = static_cast<double>(s.sxz) * x * z;
  s2(1, 1) = static_cast<double>(s.syy) * x * x;
  s2(1, 2) = static_cast<double>(s.syz) * x * z;
  s2(2, 2) = static_cast<double>(s.szz) * z * z;
  return PlaneFitAccumulator::fromRelativeSums(static_cast<double>(s.s0) * w, s1 * w, s2 * w,
                                               s.count);
}

VoxelEstimate TraversabilityEstimator::estimate(const VoxelIndex& index,
                                                const IndexedVoxel& v) const {
  return estimate(index, v, nullptr);
}

VoxelEstimate TraversabilityEstimator::estimate(const VoxelIndex& index, const IndexedVoxel& v,
                                                FootprintState* keep) const {
  if (keep) keep->valid = false;
  // The index keeps the surface bit current (isSurface on every change and the voxel below).
  if (!v.surface()) return VoxelEstimate{};

  // Scratch reused across calls; referenced once here (each access to a thread_local of a
  // shared library is a call).
  Scratch& scratch = scratchOfThisThread();
  std::vector<Neighbour>& nbrs = scratch.nbrs;
  // The footprint's columns as the first gather saw them, for the rising-face rule: which of
  // the levels [kz - down, kz + band] are occupied, and the surface voxels above v's own.
  FootprintColumns& foot = scratch.foot;
  const int foot_r = VoxelIndex::isqrt(VoxelIndex::discD2(radius_vox_));
  const int foot_w = 2 * foot_r + 1;
  const int kz_lo = static_cast<int>(v.kz) - down_k_;
  const int kz_band_hi = static_cast<int>(v.kz) + band_k_;
  // Cleared in place (assign() is a loop, not a memset).
  foot.masks.resize(static_cast<std::size_t>(foot_w) * foot_w);
  std::fill(foot.masks.begin(), foot.masks.end(), uint64_t{0});
  foot.tops.clear();
  const bool foot_masks = down_k_ + band_k_ + 1 <= 64;
  const FootRules rules = rulesFor(v);

  // The first gather reads the footprint (its columns' constants from foot_table_): the masks
  // and tops of the rising-face rule, and the sums and counts of FootprintState (the sectors
  // that hold an observation in the footprint's height range, an obstacle between step and
  // clearance, the plane's moments and the geometric step). Most estimates end there, so it
  // keeps no neighbour list: a support that grows reads the footprint's neighbours again (in
  // the same order) before its rings.
  FootprintState st;
  index.forEachColumnInDisc(
      v.kx, v.ky, foot_disc_vox_, kz_lo, static_cast<int>(v.kz) + up_k_,
      [&](int dxi, int dyi, const IndexedVoxel* first, const IndexedVoxel* last) {
        const std::size_t at = static_cast<std::size_t>(dyi + foot_r) * foot_w + (dxi + foot_r);
        const FootColumn& fc = foot_table_[at];
        uint64_t mask = 0;
        for (const IndexedVoxel* p = first; p != last; ++p) {
          const IndexedVoxel& u = *p;
          if (foot_masks && u.kz <= kz_band_hi) mask |= uint64_t{1} << (u.kz - kz_lo);
          const FootPart part = footPart(fc, u, rules);
          if (part.top) foot.tops.push_back(&u);
          addPart(st, fc, part, 1);
          if (part.ground) raiseSteps(st, part.adz, fc.d);
        }
        if (foot_masks) foot.masks[at] |= mask;
        if (seenThrough(rules, first, last)) setSeenThrough(st, at, true);
        setOccupiedColumn(st, at, true);
      });
  // The rising-face rule: the footprint's faces, from the tops the gather found (or, with more
  // levels than the masks hold, from the index).
  const FaceRise fr = foot_masks ? faceRiseOfTops(v, foot, &st) : faceRiseOfFootprint(index, v);
  st.face_rise = fr.rise;
  st.face_at = fr.at;
  PlaneFit fit;
  bool ok = false;
  if (endsAt(0, missingSectors(coveredSectors(st.seen)), st.plane, fit, ok)) {
    if (keep && fold_ok_) {
      *keep = st;
      keep->valid = true;
    }
    return finishAt(index, v, fit, ok, 0, st.plane, coveredSectors(st.seen), st);
  }

  // The support grows (x2) up to the largest radius while it cannot fit a plane (too few
  // voxels, or all on a line: one LiDAR ring). A dense but one-sided footprint (the edge of a
  // drop) is not grown, so its empty sectors keep it unknown. Each larger disc reads only the
  // ring it adds; the plane of each disc is summed over all its voxels with its own kernel.
  std::vector<FootprintState::Level>& levels = scratch.levels;
  levels.clear();
  nbrs.clear();
  // The plane voxels of the columns farther than sqrt(d2_prev) (d2_prev < 0: the whole disc),
  // and the voxels seen per sector when `seen` is given.
  const auto gatherRing = [&](double r_vox, int d2_prev, int32_t* seen) {
    index.forEachColumnInDisc(
        v.kx, v.ky, r_vox, kz_lo, static_cast<int>(v.kz) + up_k_,
        [&](int dxi, int dyi, const IndexedVoxel* first, const IndexedVoxel* last) {
          const int d2i = dxi * dxi + dyi * dyi;
          int32_t* sector_seen = seen && d2i > 0 ? &seen[sectorOf(dxi, dyi)] : nullptr;
          for (const IndexedVoxel* p = first; p != last; ++p) {
            const DiscPart part = discPart(*p, rules);
            if (sector_seen && part.seen) ++*sector_seen;
            if (part.n_eff <= 0) continue;
            Neighbour nb;
            nb.ix = static_cast<int16_t>(dxi);
            nb.iy = static_cast<int16_t>(dyi);
            nb.d2 = d2i;
            nb.n_eff = part.n_eff;
            nb.qz = part.qz;
            nbrs.push_back(nb);
          }
        },
        d2_prev);
  };
  uint8_t covered = coveredSectors(st.seen);
  gatherRing(foot_disc_vox_, -1, nullptr);  // the footprint's neighbours, first
  std::size_t level = 1;
  int missing = 8;
  for (;; ++level) {
    levels.emplace_back();
    FootprintState::Level& lv = levels.back();
    gatherRing(radii_[level] / res_, disc_d2_[level - 1], lv.seen);
    const int64_t* kq = kernel_q_[level].data();
    for (const Neighbour& nb : nbrs) {
      const int64_t w = kq[nb.d2] * nb.n_eff;
      if (w > 0) lv.plane.add(w, nb.ix, nb.iy, nb.qz, 1);
    }
    covered |= coveredSectors(lv.seen);
    missing = missingSectors(covered);
    if (endsAt(level, missing, lv.plane, fit, ok)) break;
  }
  if (keep && fold_ok_) {
    *keep = st;
    keep->grown.assign(levels.begin(), levels.end());
    keep->valid = true;
  }
  return finishAt(index, v, fit, ok, level, levels.back().plane, covered, st);
}

VoxelEstimate TraversabilityEstimator::finishAt(const VoxelIndex& index, const IndexedVoxel& v,
                                                const PlaneFit& support, bool ok, std::size_t level,
                                                const PlaneMoments& m, uint8_t covered,
                                                const FootprintState& st) const {
  // An observed drop is a hazard known as well as what was seen: its sector counts as observed.
  const uint8_t drops = dropSectors(index, v, st);
  const int missing = 8 - __builtin_popcount(static_cast<unsigned>(covered | drops));
  // A support that stayed at the footprint scores the slope and roughness of v's own level; one
  // that grew over sparse rings, the plane it grew to.
  const PlaneFit fit = ok && level == 0 ? levelPlane(st, support) : support;
  // A pseudo-observation stands for the area of one voxel, so that the variance of a fully seen
  // floor does not depend on the resolution: measurement_variance is per 0.1 m x 0.1 m.
  Support s;
  s.radius_m = radii_[level];
  s.voxels = m.count;
  s.weight = static_cast<double>(m.s0) * weight_unit_ * (res_ * res_ / 0.01);
  s.missing = missing;
  // A support grown over sparse rings covers its footprint's gaps with its discs' sectors.
  s.coverage_missing = missing;
  if (level == 0) {
    const RimCoverage rim = emptyRim(index, v, st);
    s.coverage_missing = std::max<double>(missing, rim.missing);
    // It read beyond the footprint: a change out there can change it.
    if (rim.looked) s.radius_m = std::max(s.radius_m, 2.0 * radius_vox_ * res_);
  }
  return finishWith(v, fit, ok, s, st.obstacles > 0 || st.seen_through_count > 0 || drops != 0,
                    ok ? stepOnSlope(st, fit.slope()) : 0.0, st.face_rise);
}

VoxelEstimate TraversabilityEstimator::finishWith(const IndexedVoxel& v, const PlaneFit& fit,
                                                  bool ok, const Support& s, bool blocked,
                                                  double h_geom, double face_rise) const {
  VoxelEstimate e;
  e.surface = true;
  e.blocked = blocked;
  e.missing_sectors = s.missing;
  e.support_radius_m = static_cast<float>(s.radius_m);
  e.support_voxels = s.voxels;
  e.degenerate = !ok;
  e.support_weight = static_cast<float>(s.weight);
  const double h_crit = p_.step_critical_m;

  double t_lidar = std::numeric_limits<double>::quiet_NaN();
  double var_lidar = p_.prior_variance;
  if (ok) {
    // The footprint lies within the first disc: its neighbours were all seen by the first
    // gather, whatever the support grew to.
    double h = h_geom;
    h = std::max(h, faceStep(face_rise, fit.slope()));
    const double slope = fit.slope();
    const double rough = fit.roughness();
    e.step_m = static_cast<float>(h);
    e.slope_rad = static_cast<float>(slope);
    e.roughness_m = static_cast<float>(rough);
    if (blocked || h >= h_crit || slope >= p_.slope_critical_rad ||
        rough >= p_.roughness_critical_m) {
      t_lidar = 1.0;
    } else {
      t_lidar = p_.weight_step * h / h_crit + p_.weight_slope * slope / p_.slope_critical_rad +
                p_.weight_roughness * rough / p_.roughness_critical_m;
      t_lidar = std::clamp(t_lidar, 0.0, 1.0);
    }
    const double var_bgk = 1.0 / (1.0 / p_.prior_variance + s.weight / p_.measurement_variance);
    // What was not seen of the footprint leaves the score uncertain, unless what was seen
    // already blocks it (an obstacle, a drop, ground seen through): that hazard is known.
    const double var_cov =
        blocked ? 0.0 : p_.coverage_variance * std::max(0.0, s.coverage_missing - 1.0) / 8.0;
    var_lidar = std::min(p_.prior_variance, var_bgk + var_cov);
  } else if (blocked) {
    t_lidar = 1.0;  // an obstacle in the footprint is known even without a plane
  }

  // Tactile observations: each touch observes t = tactile_t with variance tactile_variance.
  double t_out = t_lidar;
  double var_out = var_lidar;
  if (v.touches > 0) {
    const double prec = 1.0 / var_lidar + v.touches / p_.tactile_variance;
    const double t_prior = std::isnan(t_lidar) ? 0.5 : t_lidar;
    var_out = 1.0 / prec;
    t_out = var_out * (t_prior / var_lidar + v.touches * p_.tactile_t / p_.tactile_variance);
  }
  e.t = static_cast<float>(t_out);
  e.sigma2 = static_cast<float>(var_out);
  return e;
}

void TraversabilityEstimator::raiseSteps(FootprintState& st, double adz, double d) const {
  for (int k = 0; k < FootprintState::kStepAllowances; ++k) {
    st.h_geom[k] = std::max(st.h_geom[k], adz - d * tan_allowance_[k]);
  }
}

bool TraversabilityEstimator::attainsStep(const FootprintState& st, double adz, double d) const {
  // Maxima within the level's tolerance all read as that tolerance (stepOnSlope): taking away
  // the voxel that attains one changes nothing read, and is folded in.
  for (int k = 0; k < FootprintState::kStepAllowances; ++k) {
    if (st.h_geom[k] > kLevelTolerance && adz - d * tan_allowance_[k] >= st.h_geom[k]) return true;
  }
  return false;
}

double TraversabilityEstimator::stepOnSlope(const FootprintState& st, double slope) const {
  // The step as a function of the allowance's tangent is a maximum of lines, convex: between
  // two allowance slopes the chord lies on or above it, so a step is never understated.
  const double tan_s = std::tan(std::clamp(slope, 0.0, p_.slope_critical_rad));
  std::size_t k = 0;
  while (k + 2 < tan_allowance_.size() && tan_allowance_[k + 1] <= tan_s) ++k;
  const double f = std::clamp(
      (tan_s - tan_allowance_[k]) / (tan_allowance_[k + 1] - tan_allowance_[k]), 0.0, 1.0);
  // Height differences within the level's tolerance are the range noise of voxel means, not a
  // step (and a maximum there need not be kept exact: attainsStep).
  const double h0 = std::max(st.h_geom[k], kLevelTolerance);
  const double h1 = std::max(st.h_geom[k + 1], kLevelTolerance);
  const double h = h0 + f * (h1 - h0);
  if (h <= kLevelTolerance) return 0.0;
  // Less the rise the ground's own slope gives across one column: a ramp's surface voxels
  // zigzag about its plane by up to that, where its surface crosses voxel layers.
  return std::max(0.0, h - res_ * tan_s);
}

bool TraversabilityEstimator::seenThrough(const FootRules& r, const IndexedVoxel* first,
                                          const IndexedVoxel* last) {
  bool ground_below = false;  // the voxel before p is ground a step or more below v
  for (const IndexedVoxel* p = first; p != last; ++p) {
    const double dz = static_cast<double>(p->z) - r.zs;
    if (ground_below) {
      // p is the voxel right above the ground's gap (a surface voxel has none on it).
      if (dz <= r.h_crit && !(p->flags & kFlagSeenFromBelow)) return true;
      ground_below = false;
    }
    ground_below = p->surface() && dz < -r.h_crit && dz >= -r.drop;
  }
  return false;
}

void TraversabilityEstimator::setSeenThrough(FootprintState& s, std::size_t at, bool on) {
  // Beyond the state's columns (voxels finer than it keeps, a first gather only): counted.
  if (at >= 64 * FootprintState::kFaceWords) {
    s.seen_through_count += on ? 1 : 0;
    return;
  }
  const uint64_t bit = uint64_t{1} << (at & 63);
  uint64_t& w = s.seen_through[at >> 6];
  if (((w & bit) != 0) == on) return;
  w ^= bit;
  s.seen_through_count += on ? 1 : -1;
}

void TraversabilityEstimator::setOccupiedColumn(FootprintState& s, std::size_t at, bool on) {
  if (at >= 64 * FootprintState::kFaceWords) return;  // read from the index instead
  const uint64_t bit = uint64_t{1} << (at & 63);
  uint64_t& w = s.occupied_columns[at >> 6];
  w = on ? (w | bit) : (w & ~bit);
}

void TraversabilityEstimator::setFaceColumn(FootprintState& s, std::size_t at, bool on) {
  // Beyond the state's columns only voxels too fine for folding have faces: nothing reads them.
  if (at >= 64 * FootprintState::kFaceWords) return;
  const uint64_t bit = uint64_t{1} << (at & 63);
  uint64_t& w = s.face_columns[at >> 6];
  w = on ? (w | bit) : (w & ~bit);
}

VoxelEstimate TraversabilityEstimator::estimateFolding(const VoxelIndex& index,
                                                       const IndexedVoxel& v, FootprintState& st,
                                                       const ChangedVoxels& changes,
                                                       Folded* how) const {
  if (how) *how = Folded::kAnew;
  if (!st.valid || !v.surface()) return estimate(index, v, &st);
  const FootRules rules = rulesFor(v);
  const int foot_r = VoxelIndex::isqrt(VoxelIndex::discD2(radius_vox_));
  const int foot_w = 2 * foot_r + 1;
  const int foot_d2 = disc_d2_[0];
  const int kz_lo = static_cast<int>(v.kz) - down_k_;
  const int kz_hi = static_cast<int>(v.kz) + up_k_;
  // The grown discs are folded in place (an estimate made anew fills them again).
  std::vector<FootprintState::Level> levels = std::move(st.grown);
  const std::size_t n_levels = levels.size();
  const int reach_d2 = disc_d2_[n_levels];
  FootprintState s = st;
  bool again = false;        // a change the sums cannot take: gather anew
  bool faces_again = false;  // the column of the largest face changed: read the face columns
  uint64_t read[FootprintState::kFaceWords] = {};    // columns whose faces were read
  uint64_t looked[FootprintState::kFaceWords] = {};  // columns looked through again
  const auto foldChange = [&](const ChangedVoxels::Key& k, const VoxelChange& c) {
    const int dx = static_cast<int>(k.kx) - v.kx, dy = static_cast<int>(k.ky) - v.ky;
    const int d2 = dx * dx + dy * dy;
    if (again || d2 > reach_d2 || k.kz < kz_lo || k.kz > kz_hi) return;
    // The voxel itself: a new height moves every height difference, and a surface bit that
    // flips makes it another estimate; a new count (or fill) changes only its own weight,
    // folded in as any change.
    if (dx == 0 && dy == 0 && k.kz == v.kz &&
        !(c.had_before && c.has_after && c.before.z == c.after.z &&
          c.before.surface() == c.after.surface())) {
      again = true;
      return;
    }
    if (d2 <= foot_d2) {
      const std::size_t at = static_cast<std::size_t>(dy + foot_r) * foot_w + (dx + foot_r);
      const FootColumn& fc = foot_table_[at];
      const uint64_t bit = uint64_t{1} << (at & 63);
      if (!(looked[at >> 6] & bit)) {
        // Whether the column is seen through depends on its voxels together: read it, as it is
        // now, once.
        looked[at >> 6] |= bit;
        const IndexedVoxel *first, *last;
        index.columnVoxels(k.kx, k.ky, kz_lo, kz_hi, first, last);
        setSeenThrough(s, at, seenThrough(rules, first, last));
        setOccupiedColumn(s, at, first != last);
      }
      // Faces are read from the band's floor to its top; a change above reaches them only
      // through the surface bit of the voxel below it, a change of its own.
      if (fc.sector >= 0 && k.kz <= rules.kz_band_hi && !(read[at >> 6] & bit)) {
        // The column's faces, as they are now (once per column); the largest of the
        // footprint's is kept with its column: if that column's fell, the others are read
        // again below.
        read[at >> 6] |= bit;
        const double rise = changes.hasColumnFaces()
                                ? riseOfFaces(v, changes.facesBegin(c), changes.facesEnd(c))
                                : columnRise(index, v, static_cast<int>(at));
        setFaceColumn(s, at, rise != kNoFace);
        if (static_cast<int>(at) == s.face_at) {
          if (rise != kNoFace && rise >= s.face_rise) {
            s.face_rise = rise;
          } else {
            faces_again = true;
          }
        } else if (rise != kNoFace && (s.face_at < 0 || rise > s.face_rise)) {
          s.face_rise = rise;
          s.face_at = static_cast<int>(at);
        }
      }
      if (c.had_before) {
        const FootPart p = footPart(fc, c.before, rules);
        // The step is a maximum: a voxel that attained it cannot be taken out of it.
        if (p.ground && attainsStep(st, p.adz, fc.d)) {
          again = true;
          return;
        }
        addPart(s, fc, p, -1);
      }
      if (c.has_after) {
        const FootPart p = footPart(fc, c.after, rules);
        addPart(s, fc, p, 1);
        if (p.ground) raiseSteps(s, p.adz, fc.d);
      }
    }
    if (n_levels == 0) return;
    // Each disc that holds the change; its sectors count in the ring it falls in.
    std::size_t ring = 1;
    while (d2 > disc_d2_[ring]) ++ring;
    const int sector = d2 > 0 ? sectorOf(dx, dy) : -1;
    const auto fold = [&](const IndexedVoxel& u, int sign) {
      const DiscPart p = discPart(u, rules);
      if (p.seen && d2 > foot_d2) levels[ring - 1].seen[sector] += sign;
      if (p.n_eff <= 0) return;
      for (std::size_t l = ring; l <= n_levels; ++l) {
        const int64_t w = kernel_q_[l][static_cast<std::size_t>(d2)] * p.n_eff;
        if (w > 0) levels[l - 1].plane.add(w, dx, dy, p.qz, sign);
      }
    };
    if (c.had_before) fold(c.before, -1);
    if (c.has_after) fold(c.after, 1);
  };
  changes.forEachKeyNear(v.kx, v.ky, VoxelIndex::isqrt(reach_d2), foldChange);
  if (again) {
    st.grown = std::move(levels);
    return estimate(index, v, &st);
  }
  if (faces_again) {
    const FaceRise fr = faceRiseOfColumns(index, v, s.face_columns);
    s.face_rise = fr.rise;
    s.face_at = fr.at;
  }
  // The decisions estimate() would take, on the sums as they are now: the support may end at a
  // smaller disc than before, or need a larger one than was kept (gathered anew).
  PlaneFit fit;
  bool ok = false;
  int missing = missingSectors(coveredSectors(s.seen));
  std::size_t level = 0;
  bool ends = endsAt(0, missing, s.plane, fit, ok);
  uint8_t covered = coveredSectors(s.seen);
  while (!ends && level < n_levels) {
    const FootprintState::Level& lv = levels[level++];
    covered |= coveredSectors(lv.seen);
    missing = missingSectors(covered);
    ends = endsAt(level, missing, lv.plane, fit, ok);
  }
  if (!ends) {
    st.grown = std::move(levels);
    return estimate(index, v, &st);
  }
  levels.resize(level);
  if (how) *how = level ? Folded::kGrown : Folded::kFootprint;
  st = s;
  st.grown = std::move(levels);
  st.valid = true;
  return finishAt(index, v, fit, ok, level, level ? st.grown.back().plane : st.plane, covered, st);
}

double TraversabilityEstimator::faceRise(const IndexedVoxel& v, const IndexedVoxel& u,
                                         const IndexedVoxel& low) const {
  // A vertical face in a footprint column shows a step that happens within that column: the
  // risers of a stair flight seen from below, whose nosings alone lie on one smooth plane.
  // Only a face whose foot stands at the voxel's own level counts (it rises from the ground the
  // robot stands on); a stack that reaches below it is the body of a slab or a solid seen from
  // two sides (a deck's top and underside, a ramp's side wall), not a step for this voxel.
  if (&low == &u) return kNoFace;           // one voxel: a surface, not a face
  const double z_origin = -32768.0 * res_;  // height of key 0's floor
  // The endpoints of a face voxel spread from one of its boundaries to the face's end, so
  // the end lies as far beyond the mean as that boundary lies before it.
  const double top_floor = z_origin + static_cast<double>(u.kz) * res_;
  const double low_floor = z_origin + static_cast<double>(low.kz) * res_;
  const double top = std::clamp(2.0 * u.z - top_floor, static_cast<double>(u.z), top_floor + res_);
  const double foot_z =
      std::clamp(2.0 * low.z - (low_floor + res_), low_floor, static_cast<double>(low.z));
  if (foot_z < static_cast<double>(v.z) - 0.5 * res_) return kNoFace;  // a slab's body
  return top - foot_z;
}

double TraversabilityEstimator::faceStep(double rise, double slope) const {
  // The rise the ground's own slope gives across one column is not a step (a ramp's voxels
  // stack where its surface crosses a voxel boundary). Rounding is monotonic: the largest
  // rise less the allowance is the largest of the rises less it.
  if (rise == kNoFace) return 0.0;
  const double allowance = res_ * std::tan(std::min(slope, p_.slope_critical_rad));
  return std::max(0.0, rise - allowance);
}

TraversabilityEstimator::FaceRise TraversabilityEstimator::faceRiseOfTops(
    const IndexedVoxel& v, const FootprintColumns& foot, FootprintState* st) const {
  const int kz_lo = static_cast<int>(v.kz) - down_k_;
  const int foot_r = VoxelIndex::isqrt(VoxelIndex::discD2(radius_vox_));
  const int foot_w = 2 * foot_r + 1;
  FaceRise best;
  for (const IndexedVoxel* t : foot.tops) {
    const IndexedVoxel& u = *t;
    const int at = (static_cast<int>(u.ky) - v.ky + foot_r) * foot_w +
                   (static_cast<int>(u.kx) - v.kx + foot_r);
    // The lowest voxel of the stack under u, within the read range: a column's voxels lie next
    // to each other in the index, bottom up, one per level, so it is as many entries below u
    // as it is levels below it.
    const uint64_t mask = foot.masks[static_cast<std::size_t>(at)];
    int kz = static_cast<int>(u.kz) - 1;
    while (kz >= kz_lo && (mask >> (kz - kz_lo) & 1u)) --kz;
    const double rise = faceRise(v, u, *(&u - (static_cast<int>(u.kz) - (kz + 1))));
    if (rise == kNoFace) continue;
    if (st) setFaceColumn(*st, static_cast<std::size_t>(at), true);
    if (best.at < 0 || rise > best.rise) {
      best.rise = rise;
      best.at = at;
    }
  }
  return best;
}

double TraversabilityEstimator::columnRise(const VoxelIndex& index, const IndexedVoxel& v,
                                           int at) const {
  const int foot_r = VoxelIndex::isqrt(VoxelIndex::discD2(radius_vox_));
  const int foot_w = 2 * foot_r + 1;
  const IndexedVoxel *first, *last;
  index.columnVoxels(v.kx + at % foot_w - foot_r, v.ky + at / foot_w - foot_r,
                     static_cast<int>(v.kz) - down_k_, static_cast<int>(v.kz) + band_k_, first,
                     last);
  double best = kNoFace;
  for (const IndexedVoxel* p = first; p != last; ++p) {
    const IndexedVoxel& u = *p;
    if (u.kz < v.kz || !u.surface()) continue;
    const double dz = static_cast<double>(u.z) - static_cast<double>(v.z);
    if (dz <= 0.0 || dz > p_.neighbour_band_m) continue;
    // The stack under u: the entries below it whose levels follow one another.
    const IndexedVoxel* low = p;
    while (low != first && (low - 1)->kz + 1 == low->kz) --low;
    const double rise = faceRise(v, u, *low);
    if (rise != kNoFace && (best == kNoFace || rise > best)) best = rise;
  }
  return best;
}

void TraversabilityEstimator::columnFaces(const VoxelIndex& index, int kx, int ky,
                                          std::vector<ColumnFace>& out) const {
  const IndexedVoxel *first, *last;
  index.columnVoxels(kx, ky, 0, 65535, first, last);
  const double z_origin = -32768.0 * res_;
  const IndexedVoxel* low = first;  // the lowest voxel of the stack under p
  for (const IndexedVoxel* p = first; p != last; ++p) {
    if (p != first && (p - 1)->kz + 1 != p->kz) low = p;
    // faceRise()'s heights, for every voxel v: a stack that columnRise() sees cut off at the
    // bottom of its read range starts more than half a voxel below v, as the whole stack does,
    // so neither is a face for v.
    if (low == p || !p->surface()) continue;
    const double top_floor = z_origin + static_cast<double>(p->kz) * res_;
    const double low_floor = z_origin + static_cast<double>(low->kz) * res_;
    ColumnFace f;
    f.kz = p->kz;
    f.z = p->z;
    f.top = std::clamp(2.0 * p->z - top_floor, static_cast<double>(p->z), top_floor + res_);
    f.foot = std::clamp(2.0 * low->z - (low_floor + res_), low_floor, static_cast<double>(low->z));
    out.push_back(f);
  }
}

double TraversabilityEstimator::riseOfFaces(const IndexedVoxel& v, const ColumnFace* first,
                                            const ColumnFace* last) const {
  // columnRise()'s tests, in the same order.
  double best = kNoFace;
  for (const ColumnFace* f = first; f != last; ++f) {
    if (f->kz < v.kz || f->kz > static_cast<int>(v.kz) + band_k_) continue;
    const double dz = static_cast<double>(f->z) - static_cast<double>(v.z);
    if (dz <= 0.0 || dz > p_.neighbour_band_m) continue;
    if (f->foot < static_cast<double>(v.z) - 0.5 * res_) continue;  // a slab's body
    const double rise = f->top - f->foot;
    if (best == kNoFace || rise > best) best = rise;
  }
  return best;
}

TraversabilityEstimator::FaceRise TraversabilityEstimator::faceRiseOfFootprint(
    const VoxelIndex& index, const IndexedVoxel& v) const {
  const int foot_r = VoxelIndex::isqrt(VoxelIndex::discD2(radius_vox_));
  const int foot_w = 2 * foot_r + 1;
  const int d2_max = VoxelIndex::discD2(radius_vox_);
  FaceRise best;
  for (int dy = -foot_r; dy <= foot_r; ++dy) {
    for (int dx = -foot_r; dx <= foot_r; ++dx) {
      if ((dx == 0 && dy == 0) || dx * dx + dy * dy > d2_max) continue;
      const int at = (dy + foot_r) * foot_w + (dx + foot_r);
      const double rise = columnRise(index, v, at);
      if (rise != kNoFace && (best.at < 0 || rise > best.rise)) {
        best.rise = rise;
        best.at = at;
      }
    }
  }
  return best;
}

TraversabilityEstimator::FaceRise TraversabilityEstimator::faceRiseOfColumns(
    const VoxelIndex& index, const IndexedVoxel& v, const uint64_t* face_columns) const {
  FaceRise best;
  for (int w = 0; w < FootprintState::kFaceWords; ++w) {
    for (uint64_t bits = face_columns[w]; bits; bits &= bits - 1) {
      const int at = 64 * w + __builtin_ctzll(bits);
      const double rise = columnRise(index, v, at);
      if (rise != kNoFace && (best.at < 0 || rise > best.rise)) {
        best.rise = rise;
        best.at = at;
      }
    }
  }
  return best;
}

VoxelAnswer TraversabilityEstimator::infer(const VoxelIndex& index, const octomap::OcTreeKey& ck,
                                           double z_hint, double resolution) const {
  // The prediction lives in ColumnInference, which batches of queries also use with a cache.
  return inferColumn(*this, index, res_, ck, z_hint, resolution);
}

}  // namespace octotrav
