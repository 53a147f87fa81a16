#include "octree_trav/TraversabilityEstimator.h"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "octree_trav/ColumnInference.h"
#include "octree_trav/PlaneFit.h"
#include "octree_trav/Sector.h"
#include "octree_trav/SparseKernel.h"

namespace octotrav {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kWellConditioned = 0.04;  // middle/largest eigenvalue: area, not a LiDAR ring

struct Neighbour {
  float dx, dy, dz;  // [m] relative to the voxel
  float d;           // horizontal distance [m]
  float w_count;     // min(n, n_sat) / n_sat
  int d2;            // squared horizontal distance [voxel edges^2]
};
}  // namespace

struct TraversabilityEstimator::Scratch {
  std::vector<Neighbour> nbrs;
  FootprintColumns foot;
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
  tan_slope_critical_ = std::tan(p_.slope_critical_rad);
  rmax_vox_ = std::max(p_.support_radius_max_m, p_.footprint_radius_m) / res_;
  band_k_ = static_cast<int>(std::ceil(p_.neighbour_band_m / res_)) + 1;
  up_k_ = std::max(static_cast<int>(std::ceil(p_.clearance_height_m / res_)) + 1, band_k_ + 1);
  // The radii estimate() grows through: the footprint, doubled up to the largest support.
  const double r_max = rmax_vox_ * res_;
  for (double r = std::min(p_.footprint_radius_m, r_max);; r = std::min(2.0 * r, r_max)) {
    const double r_vox = r / res_;
    std::vector<double> table(static_cast<std::size_t>(r_vox * r_vox + 1e-9) + 1);
    for (std::size_t d2 = 0; d2 < table.size(); ++d2) {
      const float d = static_cast<float>(std::sqrt(static_cast<double>(d2)) * res_);
      table[d2] = sparseKernel(d, r + 0.5 * res_);
    }
    kernel_positive_.push_back(
        std::all_of(table.begin(), table.end(), [](double k) { return k > 0.0; }));
    kernel_tables_.push_back(std::move(table));
    if (r >= r_max - 1e-9) break;
  }
  dist_table_.resize(static_cast<std::size_t>(VoxelIndex::discD2(rmax_vox_)) + 1);
  for (std::size_t d2 = 0; d2 < dist_table_.size(); ++d2) {
    dist_table_[d2] = static_cast<float>(std::sqrt(static_cast<double>(d2)) * res_);
  }
  // The footprint's columns, as the first gather needs them: the same values it would compute.
  const double r_first = std::min(p_.footprint_radius_m, r_max);
  foot_disc_vox_ = r_first / res_;
  const int foot_r = VoxelIndex::isqrt(VoxelIndex::discD2(radius_vox_));
  const std::vector<double>& kernel0 = kernel_tables_.front();
  foot_table_.clear();
  for (int dy = -foot_r; dy <= foot_r; ++dy) {
    for (int dx = -foot_r; dx <= foot_r; ++dx) {
      const int d2 = dx * dx + dy * dy;
      FootColumn c;
      c.dx = static_cast<float>(dx * res_);
      c.dy = static_cast<float>(dy * res_);
      c.d = static_cast<std::size_t>(d2) < dist_table_.size()
                ? dist_table_[static_cast<std::size_t>(d2)]
                : static_cast<float>(std::sqrt(static_cast<double>(d2)) * res_);
      c.k0 = static_cast<std::size_t>(d2) < kernel0.size()
                 ? kernel0[static_cast<std::size_t>(d2)]
                 : sparseKernel(c.d, r_first + 0.5 * res_);
      c.sector = d2 == 0 ? -1 : sectorOf(dx, dy);
      foot_table_.push_back(c);
    }
  }
}

TravState TraversabilityEstimator::state(float t, float sigma2) const {
  if (std::isnan(t) || std::isnan(sigma2) || sigma2 >= p_.sigma2_threshold) {
    return TravState::kUnknown;
  }
  return t < p_.t_threshold ? TravState::kTraversable : TravState::kNonTraversable;
}

VoxelEstimate TraversabilityEstimator::estimate(const VoxelIndex& index,
                                                const IndexedVoxel& v) const {
  VoxelEstimate e;
  // The index keeps the surface bit current (isSurface on every change and the voxel below).
  e.surface = v.surface();
  if (!e.surface) return e;

  const double zs = v.z;
  const double band = p_.neighbour_band_m;
  const double h_crit = p_.step_critical_m;
  const double clearance = p_.clearance_height_m;
  const int n_sat = std::max(1, p_.saturation_points);

  // Gathers, within support radius r: the surface voxels of the neighbourhood (in canonical
  // index order), which of the 8 sectors around the voxel hold any observation in the
  // footprint's height range (ground, or an obstacle that blocks it: a drop leaves its sectors
  // empty), and whether an obstacle stands inside the footprint between step and clearance.
  // Scratch reused across calls; referenced once here (each access to a thread_local of a
  // shared library is a call).
  Scratch& scratch = scratchOfThisThread();
  std::vector<Neighbour>& nbrs = scratch.nbrs;
  // The footprint's columns as the first gather saw them, for the rising-face rule: which of
  // the levels [kz - band, kz + band] are occupied, and the surface voxels above v's own.
  FootprintColumns& foot = scratch.foot;
  const int foot_r = VoxelIndex::isqrt(VoxelIndex::discD2(radius_vox_));
  const int foot_w = 2 * foot_r + 1;
  const int kz_lo = static_cast<int>(v.kz) - band_k_;
  const int kz_band_hi = static_cast<int>(v.kz) + band_k_;
  // Cleared in place (assign() is a loop, not a memset).
  foot.masks.resize(static_cast<std::size_t>(foot_w) * foot_w);
  std::fill(foot.masks.begin(), foot.masks.end(), uint64_t{0});
  foot.tops.clear();
  const bool foot_masks = 2 * band_k_ + 1 <= 64;
  std::array<bool, 8> covered{};
  bool blocked = false;
  nbrs.clear();
  const float* dist_table = dist_table_.data();
  const int n_dist = static_cast<int>(dist_table_.size());
  const float inv_sat = 1.0f / static_cast<float>(n_sat);
  // The footprint-level plane sums and the geometric step are taken in the first gather itself
  // (most estimates end there); a grown support refits from the neighbour list.
  PlaneFitAccumulator acc0;
  double W0 = 0.0;
  double h_geom = 0.0;  // max |dz| - d tan(s*) over the footprint's neighbours
  const double tan_s = tan_slope_critical_;
  // A pseudo-observation stands for the area of one voxel, so that the variance of a fully seen
  // floor does not depend on the resolution: measurement_variance is per 0.1 m x 0.1 m.
  const double area_scale = res_ * res_ / 0.01;
  // The first gather reads the footprint (its columns' constants from foot_table_): the masks
  // and tops of the rising-face rule, the sectors, an obstacle in the footprint, the plane sums
  // and the geometric step. Most estimates end there, so it keeps no neighbour list: a support
  // that grows reads the footprint's neighbours again (in the same order) before its rings.
  const auto gatherFootprint = [&]() {
    const int vkz = v.kz;
    index.forEachColumnInDisc(
        v.kx, v.ky, foot_disc_vox_, kz_lo, vkz + up_k_,
        [&](int dxi, int dyi, const IndexedVoxel* first, const IndexedVoxel* last) {
          const std::size_t at = static_cast<std::size_t>(dyi + foot_r) * foot_w + (dxi + foot_r);
          const FootColumn& fc = foot_table_[at];
          uint64_t mask = 0;
          bool seen = false, obstacle = false;
          for (const IndexedVoxel* p = first; p != last; ++p) {
            const IndexedVoxel& u = *p;
            const double dz = static_cast<double>(u.z) - zs;
            if (u.kz <= kz_band_hi) {
              if (foot_masks) mask |= uint64_t{1} << (u.kz - kz_lo);
              if (u.kz >= vkz && fc.sector >= 0 && u.surface() && dz > 0.0 && dz <= band) {
                foot.tops.push_back(&u);
              }
            }
            seen |= dz >= -band && dz <= clearance;
            obstacle |= dz > h_crit && dz <= clearance;
            if (u.surface() && std::abs(dz) <= band) {
              const int n_eff = (u.flags & kFlagFilled) ? n_sat : std::min<int>(u.n, n_sat);
              if (n_eff <= 0) continue;
              // Bayesian generalized kernel inference: each supporting voxel is a
              // pseudo-observation of weight k(d) * min(n, n_sat) / n_sat; the same weights
              // fit the plane.
              const float w_count = static_cast<float>(n_eff) * inv_sat;
              const float fdz = static_cast<float>(dz);
              const double w = fc.k0 * w_count;
              acc0.addRelative(fc.dx, fc.dy, fdz, w);
              W0 += w * area_scale;
              h_geom = std::max(h_geom, std::abs(static_cast<double>(fdz)) - fc.d * tan_s);
            }
          }
          if (foot_masks) foot.masks[at] |= mask;
          if (seen && fc.sector >= 0) covered[static_cast<std::size_t>(fc.sector)] = true;
          blocked |= obstacle;
        });
  };
  // A grown support's gathers: the sectors and the neighbours of the columns farther than
  // sqrt(d2_prev) (each larger disc reads only the ring it adds; d2_prev < 0: the whole disc).
  const auto gatherRing = [&](double r_m, int d2_prev) {
    index.forEachColumnInDisc(
        v.kx, v.ky, r_m / res_, kz_lo, static_cast<int>(v.kz) + up_k_,
        [&](int dxi, int dyi, const IndexedVoxel* first, const IndexedVoxel* last) {
          const int d2i = dxi * dxi + dyi * dyi;
          const float fdx = static_cast<float>(dxi * res_);
          const float fdy = static_cast<float>(dyi * res_);
          const float d = d2i < n_dist
                              ? dist_table[d2i]
                              : static_cast<float>(std::sqrt(static_cast<double>(d2i)) * res_);
          bool seen = false;
          for (const IndexedVoxel* p = first; p != last; ++p) {
            const IndexedVoxel& u = *p;
            const double dz = static_cast<double>(u.z) - zs;
            seen |= dz >= -band && dz <= clearance;
            if (u.surface() && std::abs(dz) <= band) {
              const int n_eff = (u.flags & kFlagFilled) ? n_sat : std::min<int>(u.n, n_sat);
              if (n_eff <= 0) continue;
              Neighbour nb;
              nb.dx = fdx;
              nb.dy = fdy;
              nb.dz = static_cast<float>(dz);
              nb.d = d;
              nb.w_count = static_cast<float>(n_eff) * inv_sat;
              nb.d2 = d2i;
              nbrs.push_back(nb);
            }
          }
          if (seen && d2i > 0) covered[static_cast<std::size_t>(sectorOf(dxi, dyi))] = true;
        },
        d2_prev);
  };

  // Support: the footprint first, grown (x2) up to the largest radius only while it cannot fit
  // a plane (too few voxels, or all on a line: one LiDAR ring). A dense but one-sided footprint
  // (the edge of a drop) is not grown, so its empty sectors keep it unknown.
  const double r_max = rmax_vox_ * res_;
  double r = std::min(p_.footprint_radius_m, r_max);
  const double r_first = r;
  PlaneFit fit;
  bool ok = false;
  int support = 0;
  bool blocked_foot = false;
  double W = 0.0;
  // The kernel at the support radii the growth visits, tabulated by squared column distance
  // (the same values sparseKernel gives, without a sin and a cos per neighbour).
  const auto kernelAt = [this](std::size_t lvl, double radius, const Neighbour& nb) {
    if (lvl < kernel_tables_.size() && std::size_t(nb.d2) < kernel_tables_[lvl].size()) {
      return kernel_tables_[lvl][std::size_t(nb.d2)];
    }
    return sparseKernel(nb.d, radius + 0.5 * res_);
  };
  std::size_t level = 0;
  int d2_prev = -1;
  for (bool first = true;; first = false, ++level) {
    if (first) {
      gatherFootprint();
    } else {
      if (level == 1) gatherRing(r_first, -1);  // the footprint's neighbours, first
      gatherRing(r, d2_prev);
    }
    d2_prev = static_cast<int>(std::floor((r / res_) * (r / res_) + 1e-9));
    if (first) blocked_foot = blocked;
    // A sparse support (fewer voxels than a quarter of the disc's columns: rings, not a
    // surface) with two or more unobserved sectors grows whatever its plane, so its size (the
    // voxels of positive weight, as the accumulator counts them) decides that before any fit;
    // a dense one-sided support does not grow.
    const int missing = 8 - static_cast<int>(std::count(covered.begin(), covered.end(), true));
    const double disc_columns = kPi * (r / res_) * (r / res_);
    const bool last = r >= r_max - 1e-9;
    if (!last && missing > 1) {
      int count = first ? acc0.count() : 0;
      if (!first) {
        // Every neighbour has a count; where the kernel is positive over the whole disc, every
        // one of them has a weight.
        if (level < kernel_positive_.size() && kernel_positive_[level]) {
          count = static_cast<int>(nbrs.size());
        } else {
          for (const Neighbour& nb : nbrs) count += kernelAt(level, r, nb) * nb.w_count > 0.0;
        }
      }
      if (count < 0.25 * disc_columns) {
        r = std::min(2.0 * r, r_max);
        continue;
      }
    }
    PlaneFitAccumulator acc;
    if (first) {
      acc = acc0;
      W = W0;
    } else {
      W = 0.0;
      for (const Neighbour& nb : nbrs) {
        const double w = kernelAt(level, r, nb) * nb.w_count;
        acc.addRelative(nb.dx, nb.dy, nb.dz, w);
        W += w * area_scale;
      }
    }
    support = acc.count();
    ok =
        support >= p_.min_support_voxels && acc.solve(fit) && fit.wellConditioned(kWellConditioned);
    if (ok || last) break;
    r = std::min(2.0 * r, r_max);
  }
  blocked = blocked_foot;
  e.blocked = blocked;
  e.missing_sectors = 8 - static_cast<int>(std::count(covered.begin(), covered.end(), true));
  e.support_radius_m = static_cast<float>(r);
  e.support_voxels = support;
  e.degenerate = !ok;
  e.support_weight = static_cast<float>(W);

  double t_lidar = std::numeric_limits<double>::quiet_NaN();
  double var_lidar = p_.prior_variance;
  if (ok) {
    // The footprint lies within the first disc: its neighbours were all seen by the first
    // gather, whatever the support grew to.
    double h = h_geom;
    h = std::max(h, risingFaceStep(index, v, fit.slope(), foot_masks ? &foot : nullptr));
    const double s = fit.slope();
    const double rough = fit.roughness();
    e.step_m = static_cast<float>(h);
    e.slope_rad = static_cast<float>(s);
    e.roughness_m = static_cast<float>(rough);
    if (blocked || h >= h_crit || s >= p_.slope_critical_rad || rough >= p_.roughness_critical_m) {
      t_lidar = 1.0;
    } else {
      t_lidar = p_.weight_step * h / h_crit + p_.weight_slope * s / p_.slope_critical_rad +
                p_.weight_roughness * rough / p_.roughness_critical_m;
      t_lidar = std::clamp(t_lidar, 0.0, 1.0);
    }
    const double var_bgk = 1.0 / (1.0 / p_.prior_variance + W / p_.measurement_variance);
    const double var_cov = p_.coverage_variance * std::max(0, e.missing_sectors - 1) / 8.0;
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

double TraversabilityEstimator::risingFaceStep(const VoxelIndex& index, const IndexedVoxel& v,
                                               double slope, const FootprintColumns* foot) const {
  // A vertical face in a footprint column shows a step that happens within that column: the
  // risers of a stair flight seen from below, whose nosings alone lie on one smooth plane.
  // Only a face whose foot stands at the voxel's own level counts (it rises from the ground the
  // robot stands on); a stack that reaches below it is the body of a slab or a solid seen from
  // two sides (a deck's top and underside, a ramp's side wall), not a step for this voxel.
  const double zs = v.z;
  const double tol = 0.5 * res_;
  // The rise the ground's own slope gives across one column is not a step (a ramp's voxels
  // stack where its surface crosses a voxel boundary).
  const double allowance = res_ * std::tan(std::min(slope, p_.slope_critical_rad));
  const double r_foot2 = radius_vox_ * radius_vox_ + 1e-9;
  const int kz_lo = static_cast<int>(v.kz) - band_k_;  // inside the read range
  const double z_origin = -32768.0 * res_;             // height of key 0's floor
  const int foot_r = VoxelIndex::isqrt(VoxelIndex::discD2(radius_vox_));
  const int foot_w = 2 * foot_r + 1;
  double h = 0.0;
  const auto face = [&](const IndexedVoxel& u) {
    // The lowest voxel of the stack under u, within the read range.
    const IndexedVoxel* low = &u;
    if (foot) {
      const uint64_t mask =
          foot->masks[static_cast<std::size_t>(static_cast<int>(u.ky) - v.ky + foot_r) * foot_w +
                      (static_cast<int>(u.kx) - v.kx + foot_r)];
      int kz = static_cast<int>(u.kz) - 1;
      while (kz >= kz_lo && (mask >> (kz - kz_lo) & 1u)) --kz;
      // A column's voxels lie next to each other in the index, bottom up, one per level: the
      // stack's lowest voxel is as many entries below u as it is levels below it.
      low = &u - (static_cast<int>(u.kz) - (kz + 1));
    } else {
      for (int kz = static_cast<int>(u.kz) - 1; kz >= kz_lo; --kz) {
        const IndexedVoxel* b =
            index.find(octomap::OcTreeKey(u.kx, u.ky, static_cast<uint16_t>(kz)));
        if (!b) break;
        low = b;
      }
    }
    if (low == &u) return;  // one voxel: a surface, not a face
    // The endpoints of a face voxel spread from one of its boundaries to the face's end, so
    // the end lies as far beyond the mean as that boundary lies before it.
    const double top_floor = z_origin + static_cast<double>(u.kz) * res_;
    const double low_floor = z_origin + static_cast<double>(low->kz) * res_;
    const double top =
        std::clamp(2.0 * u.z - top_floor, static_cast<double>(u.z), top_floor + res_);
    const double foot_z =
        std::clamp(2.0 * low->z - (low_floor + res_), low_floor, static_cast<double>(low->z));
    if (foot_z < zs - tol) return;  // reaches below the voxel: a slab's body, not a riser
    h = std::max(h, top - foot_z - allowance);
  };
  if (foot) {
    for (const IndexedVoxel* u : foot->tops) face(*u);
    return h;
  }
  index.forEachInDisc(v.kx, v.ky, radius_vox_, static_cast<int>(v.kz),
                      static_cast<int>(v.kz) + band_k_, [&](const IndexedVoxel& u) {
                        if (!u.surface() || (u.kx == v.kx && u.ky == v.ky)) return;
                        const double dz = static_cast<double>(u.z) - zs;
                        if (dz <= 0.0 || dz > p_.neighbour_band_m) return;
                        const double dxv = static_cast<double>(u.kx) - v.kx;
                        const double dyv = static_cast<double>(u.ky) - v.ky;
                        if (dxv * dxv + dyv * dyv > r_foot2) return;
                        face(u);
                      });
  return h;
}

VoxelAnswer TraversabilityEstimator::infer(const VoxelIndex& index, const octomap::OcTreeKey& ck,
                                           double z_hint, double resolution) const {
  // The prediction lives in ColumnInference, which batches of queries also use with a cache.
  return inferColumn(*this, index, res_, ck, z_hint, resolution);
}

}  // namespace octotrav
