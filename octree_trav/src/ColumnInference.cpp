#include "octree_trav/ColumnInference.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "octree_trav/PlaneFit.h"
#include "octree_trav/SparseKernel.h"
#include "octree_trav/TravOcTreeNode.h"

namespace octotrav {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kWellConditioned = 0.04;  // as the estimator's: an area, not a LiDAR ring
constexpr std::size_t kMaxCachedCells = 1u << 16;

/// The columns VoxelIndex::forEachInDisc visits for a radius of r_vox voxel edges around
/// (kx, ky): those of the cells that meet the square of half-width floor(r_vox), with
/// dy in [-floor(r_vox), floor(r_vox)] and a squared distance of at most floor(r_vox^2). (Where
/// r_vox lies just below an integer, as 0.7 m / 0.1 m does, a column at dx = +-ceil(r_vox),
/// dy = 0 passes the distance test and is visited when its cell is read: the prediction keeps
/// reading the disc exactly so.)
struct Disc {
  int kx, ky, r, r2i, cx0, cx1, y0, y1;
  Disc(int x, int y, double r_vox)
      : kx(x),
        ky(y),
        r(static_cast<int>(r_vox)),
        r2i(static_cast<int>(std::floor(r_vox * r_vox + 1e-9))),
        cx0(std::max(0, x - r) >> VoxelIndex::kCellBits),
        cx1(std::min(65535, x + r) >> VoxelIndex::kCellBits),
        y0(std::max(0, y - r)),
        y1(std::min(65535, y + r)) {}
  bool holds(int ux, int uy) const {
    const int dx = ux - kx, dy = uy - ky;
    return (ux >> VoxelIndex::kCellBits) >= cx0 && (ux >> VoxelIndex::kCellBits) <= cx1 &&
           uy >= y0 && uy <= y1 && dx * dx + dy * dy <= r2i;
  }
};

/// The sector (of 8) the prediction files an offset under: that of its angle, atan2 in
/// [0, 2 pi) over pi/4. Off the axes and diagonals the octant follows from comparisons alone
/// (an integer offset lies far from a boundary on the scale of rounding); on them the angle is
/// computed as before, so that every boundary case falls where it always did.
int sectorOf(int ix, int iy, double dx, double dy) {
  const int ax = std::abs(ix), ay = std::abs(iy);
  if (ix == 0 || iy == 0 || ax == ay) {
    double ang = std::atan2(dy, dx);
    if (ang < 0) ang += 2 * kPi;
    return std::min(7, static_cast<int>(ang / (kPi / 4)));
  }
  if (iy > 0) {
    if (ix > 0) return ay < ax ? 0 : 1;
    return ay > ax ? 2 : 3;
  }
  if (ix < 0) return ay < ax ? 4 : 5;
  return ay > ax ? 6 : 7;
}
}  // namespace

ColumnInference::ColumnInference(const TraversabilityEstimator& estimator, const VoxelIndex& index,
                                 double res, bool cache)
    : est_(estimator), index_(index), res_(res), use_cache_(cache) {}

ColumnInference::Entry ColumnInference::entryOf(const IndexedVoxel& u) const {
  const int n_sat = std::max(1, est_.params().saturation_points);
  Entry e;
  e.kx = u.kx;
  e.ky = u.ky;
  e.z = u.z;
  e.t_q = u.t_q;
  e.n_eff = static_cast<uint16_t>((u.flags & kFlagFilled) ? n_sat : std::min<int>(u.n, n_sat));
  e.surface = u.surface();
  return e;
}

const std::vector<ColumnInference::Entry>& ColumnInference::cachedCell(int cx, int cy, int kz_lo,
                                                                       int kz_hi) {
  const uint64_t key = (static_cast<uint64_t>(VoxelIndex::cellOf(cx << VoxelIndex::kCellBits,
                                                                 cy << VoxelIndex::kCellBits))
                        << 32) |
                       (static_cast<uint64_t>(kz_lo) << 16) | static_cast<uint64_t>(kz_hi);
  auto it = cells_.find(key);
  if (it != cells_.end()) return it->second;
  std::vector<Entry>& out = cells_[key];
  index_.forEachInCell(cx, cy, kz_lo, kz_hi,
                       [&](const IndexedVoxel& u) { out.push_back(entryOf(u)); });
  return out;
}

template <typename F>
void ColumnInference::forEachInDisc(int kx, int ky, double r_vox, int kz_lo, int kz_hi, F&& f) {
  if (!use_cache_) {
    index_.forEachInDisc(kx, ky, r_vox, kz_lo, kz_hi,
                         [&](const IndexedVoxel& u) { f(entryOf(u)); });
    return;
  }
  // The same voxels in the same order as the index's: cells by (cy, cx), each in its own order.
  if (kz_hi < kz_lo) return;
  const int lo = std::clamp(kz_lo, 0, 65535), hi = std::min(kz_hi, 65535);
  if (hi < lo) return;
  const Disc disc(kx, ky, r_vox);
  for (int cy = disc.y0 >> VoxelIndex::kCellBits; cy <= (disc.y1 >> VoxelIndex::kCellBits); ++cy) {
    for (int cx = disc.cx0; cx <= disc.cx1; ++cx) {
      for (const Entry& e : cachedCell(cx, cy, lo, hi)) {
        if (disc.holds(e.kx, e.ky)) f(e);
      }
    }
  }
}

void ColumnInference::gather(const octomap::OcTreeKey& ck, double r, int kz_lo, int kz_hi,
                             double z_hint) {
  const RobotParams& p = est_.params();
  const double clearance = p.clearance_height_m;
  const double r_foot = p.footprint_radius_m;
  const int n_sat = std::max(1, p.saturation_points);
  cand_.clear();
  obstacles_.clear();
  forEachInDisc(ck[0], ck[1], r / res_, kz_lo, kz_hi, [&](const Entry& u) {
    const int ix = static_cast<int>(u.kx) - ck[0], iy = static_cast<int>(u.ky) - ck[1];
    const double dx = (static_cast<double>(u.kx) - ck[0]) * res_;
    const double dy = (static_cast<double>(u.ky) - ck[1]) * res_;
    const double d2 = dx * dx + dy * dy;
    if (d2 <= r_foot * r_foot + 1e-9) obstacles_.push_back({d2, u.z, u.kx, u.ky});
    if (!u.surface || std::abs(u.z - z_hint) > clearance) return;
    if (u.n_eff <= 0 || u.t_q == TravOcTreeNode::kNoScore) return;
    cand_.push_back({dx, dy, u.z, std::sqrt(d2), static_cast<double>(u.n_eff) / n_sat,
                     static_cast<double>(u.t_q) / 65534.0, u.kx, u.ky, sectorOf(ix, iy, dx, dy)});
  });
}

bool ColumnInference::support(const octomap::OcTreeKey& ck, double r, double z_hint) {
  const RobotParams& p = est_.params();
  const Disc disc(ck[0], ck[1], r / res_);
  sup_.clear();
  covered_.fill(false);
  const Candidate* ref = nullptr;
  for (const Candidate& c : cand_) {
    if (!disc.holds(c.kx, c.ky)) continue;
    if (!ref || std::abs(c.z - z_hint) < std::abs(ref->z - z_hint)) ref = &c;
  }
  if (ref) {
    const double z_ref = ref->z;
    for (const Candidate& c : cand_) {
      if (!disc.holds(c.kx, c.ky) || std::abs(c.z - z_ref) > p.neighbour_band_m) continue;
      sup_.push_back(&c);
      covered_[c.sector] = true;
    }
  }
  const int missing = 8 - static_cast<int>(std::count(covered_.begin(), covered_.end(), true));
  return missing <= 1 && static_cast<int>(sup_.size()) >= p.min_support_voxels;
}

VoxelAnswer ColumnInference::infer(const octomap::OcTreeKey& ck, double z_hint, double resolution) {
  if (cells_.size() > kMaxCachedCells) cells_.clear();
  VoxelAnswer a;
  const RobotParams& p = est_.params();
  const double clearance = p.clearance_height_m;
  const double r_foot = p.footprint_radius_m;
  const double r_max = est_.readRadiusVoxels() * res_;
  const auto key_of = [&](double z) {
    return static_cast<int>(std::floor(z / resolution)) + 32768;
  };
  const int kz_lo = key_of(z_hint - clearance) - 1, kz_hi = key_of(z_hint + 2 * clearance) + 1;

  // The support grows from the footprint, doubling up to the largest radius, until it surrounds
  // the column. The footprint is read on its own (most predictions end there); the larger radii
  // filter one read of the largest disc.
  double r = std::min(r_foot, r_max);
  gather(ck, r, kz_lo, kz_hi, z_hint);
  bool ok = support(ck, r, z_hint);
  if (!ok && r < r_max - 1e-9) {
    gather(ck, r_max, kz_lo, kz_hi, z_hint);
    // Every support is a subset of these candidates: if all of them leave two sectors empty
    // (or are too few), so does every radius, and nothing answers.
    std::array<bool, 8> any{};
    for (const Candidate& c : cand_) any[c.sector] = true;
    if (std::count(any.begin(), any.end(), false) > 1 ||
        static_cast<int>(cand_.size()) < p.min_support_voxels) {
      return a;
    }
    do {
      r = std::min(2.0 * r, r_max);
      ok = support(ck, r, z_hint);
    } while (!ok && r < r_max - 1e-9);
  }
  if (!ok) return a;

  // The kernel-weighted plane gives the ground height; the kernel-weighted mean of the
  // surrounding scores is the prediction, their spread adds to its variance.
  PlaneFitAccumulator acc;
  double sk = 0, skt = 0, W = 0;
  const double area_scale = res_ * res_ / 0.01;
  std::vector<double>& kern = kernel_;
  kern.clear();
  for (const Candidate* c : sup_) {
    const double k = sparseKernel(c->d, r + 0.5 * res_) * c->w;
    kern.push_back(k);
    acc.add(Eigen::Vector3d(c->dx, c->dy, c->z), k);
    sk += k;
    skt += k * c->t;
    W += k * area_scale;
  }
  PlaneFit fit;
  if (!(sk > 0) || !acc.solve(fit) || !fit.wellConditioned(kWellConditioned)) return a;
  const double t_mean = skt / sk;
  double spread = 0;
  for (std::size_t i = 0; i < sup_.size(); ++i) {
    spread += kern[i] * (sup_[i]->t - t_mean) * (sup_[i]->t - t_mean);
  }
  spread /= sk;
  const Eigen::Vector3d& n = fit.normal;
  const double z_pred =
      fit.centroid.z() -
      (n.x() * (0.0 - fit.centroid.x()) + n.y() * (0.0 - fit.centroid.y())) / std::max(1e-6, n.z());
  const Disc disc(ck[0], ck[1], r / res_);
  bool blocked = false;
  for (const Obstacle& o : obstacles_) {
    if (!disc.holds(o.kx, o.ky)) continue;
    const double dz = o.z - z_pred;
    if (dz > p.step_critical_m && dz <= clearance) blocked = true;
  }
  double t = blocked ? 1.0 : t_mean;
  if (fit.slope() >= p.slope_critical_rad) t = 1.0;
  const double var = std::min(p.prior_variance,
                              1.0 / (1.0 / p.prior_variance + W / p.measurement_variance) + spread);
  const int kz = key_of(z_pred);
  if (kz < 0 || kz > 65535) return a;
  a.found = true;
  a.key = octomap::OcTreeKey(ck[0], ck[1], static_cast<uint16_t>(kz));
  a.t = static_cast<float>(t);
  a.sigma2 = static_cast<float>(var);
  a.state = est_.state(a.t, a.sigma2);
  a.flags = kFlagInferred;
  return a;
}

VoxelAnswer inferColumn(const TraversabilityEstimator& estimator, const VoxelIndex& index,
                        double res, const octomap::OcTreeKey& column_key, double z_hint,
                        double resolution) {
  return ColumnInference(estimator, index, res, false).infer(column_key, z_hint, resolution);
}

}  // namespace octotrav
