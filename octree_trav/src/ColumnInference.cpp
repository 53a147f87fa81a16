#include "octree_trav/ColumnInference.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "octree_trav/PlaneFit.h"
#include "octree_trav/SparseKernel.h"
#include "octree_trav/TravOcTreeNode.h"

namespace octotrav {

namespace {
/// The level (key) of height z [m] at the given resolution.
int levelOf(double z, double resolution) {
  return static_cast<int>(std::floor(z / resolution)) + 32768;
}
constexpr double kPi = 3.14159265358979323846;
constexpr double kWellConditioned = 0.04;  // as the estimator's: an area, not a LiDAR ring
constexpr std::size_t kMaxCachedCells = 1u << 16;
constexpr uint64_t kEmptySlot = ~uint64_t{0};  // no cell and kz window has this key

/// The home slot of a key in a table of 2^bits slots: the product's top bits, which every bit of
/// the key reaches.
std::size_t slotOf(uint64_t key, int bits) {
  return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> (64 - bits));
}

/// The columns VoxelIndex::forEachInDisc visits for a radius of r_vox voxel edges around
/// (kx, ky): those at a squared distance of at most VoxelIndex::discD2(r_vox).
struct Disc {
  int kx = 0, ky = 0, r = -1, r2i = -1, cx0 = 0, cx1 = -1, y0 = 0, y1 = -1;
  Disc() = default;
  Disc(int x, int y, double r_vox)
      : kx(x),
        ky(y),
        r(VoxelIndex::isqrt(VoxelIndex::discD2(r_vox))),
        r2i(VoxelIndex::discD2(r_vox)),
        cx0(std::max(0, x - r) >> VoxelIndex::kCellBits),
        cx1(std::min(65535, x + r) >> VoxelIndex::kCellBits),
        y0(std::max(0, y - r)),
        y1(std::min(65535, y + r)) {}
  /// For any column of the key space, the distance test alone decides (|dx| and |dy| <= r
  /// follow from it): the per-offset tables of a batch rely on that.
  bool holds(int ux, int uy) const {
    const int dx = ux - kx, dy = uy - ky;
    const int cx = ux >> VoxelIndex::kCellBits;
    return (cx >= cx0) & (cx <= cx1) & (uy >= y0) & (uy <= y1) & (dx * dx + dy * dy <= r2i);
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

/// atan2 within 2e-5 rad (a polynomial for atan on [0, 1], folded into the quadrants): bounds
/// tests only, which leave a wide margin.
double roughAtan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double hi = std::max(ax, ay);
  if (hi == 0.0) return 0.0;
  const double a = std::min(ax, ay) / hi, a2 = a * a;
  double r =
      a * (0.9998660 + a2 * (-0.3302995 + a2 * (0.1801410 + a2 * (-0.0851330 + a2 * 0.0208351))));
  if (ay > ax) r = kPi / 2 - r;
  if (x < 0) r = kPi - r;
  return y < 0 ? -r : r;
}

/// Marks the sectors (of 8) that a lattice point of the box of offsets [x0, x1] x [y0, y1] can
/// fall in: those the box's range of angles meets, closed and wider by far more than the error
/// of roughAtan2 (a point on a boundary may go either way).
void markSectors(int x0, int x1, int y0, int y1, std::array<bool, 8>& possible) {
  if (x0 <= 0 && 0 <= x1 && y0 <= 0 && 0 <= y1) {
    possible.fill(true);
    return;
  }
  const double mid = roughAtan2(0.5 * (y0 + y1), 0.5 * (x0 + x1));
  double lo = 0, hi = 0;
  for (const int x : {x0, x1}) {
    for (const int y : {y0, y1}) {
      double rel = roughAtan2(static_cast<double>(y), static_cast<double>(x)) - mid;
      if (rel > kPi) rel -= 2 * kPi;
      if (rel < -kPi) rel += 2 * kPi;
      lo = std::min(lo, rel);
      hi = std::max(hi, rel);
    }
  }
  constexpr double kSlack = 1e-3, kOctant = kPi / 4;
  double a0 = mid + lo - kSlack;
  while (a0 < 0) a0 += 2 * kPi;
  const double a1 = a0 + (hi - lo) + 2 * kSlack;
  for (int o = static_cast<int>(std::floor(a0 / kOctant)); o * kOctant <= a1; ++o) {
    possible[static_cast<std::size_t>(o % 8)] = true;
  }
}
}  // namespace

ColumnInference::ColumnInference(const TraversabilityEstimator& estimator, const VoxelIndex& index,
                                 double res, bool cache)
    : est_(estimator),
      index_(index),
      res_(res),
      use_cache_(cache),
      table_r_(static_cast<int>(estimator.readRadiusVoxels()) + 2),
      r_first_(
          std::min(estimator.params().footprint_radius_m, estimator.readRadiusVoxels() * res)) {
  if (!use_cache_) return;
  const int w = 2 * table_r_ + 1;
  sectors_.resize(static_cast<std::size_t>(w) * w);
  for (int iy = -table_r_; iy <= table_r_; ++iy) {
    for (int ix = -table_r_; ix <= table_r_; ++ix) {
      sectors_[static_cast<std::size_t>(iy + table_r_) * w + (ix + table_r_)] =
          static_cast<int8_t>(sectorOf(ix, iy, ix * res_, iy * res_));
    }
  }
  // grow()'s discs from the footprint on; an offset past the last is in none of them.
  const double r_max = estimator.readRadiusVoxels() * res_;
  std::vector<int> r2;
  for (double q = r_first_; q < r_max - 1e-9;) {
    q = std::min(2.0 * q, r_max);
    r2.push_back(VoxelIndex::discD2(q / res_));
  }
  level_by_d2_.resize(static_cast<std::size_t>(2 * table_r_ * table_r_) + 1);
  for (std::size_t d2 = 0; d2 < level_by_d2_.size(); ++d2) {
    std::size_t l = 0;
    while (l < r2.size() && static_cast<int>(d2) > r2[l]) ++l;
    level_by_d2_[d2] = static_cast<uint8_t>(l);
  }
}

int ColumnInference::sectorAt(int ix, int iy) const {
  if (use_cache_ && std::abs(ix) <= table_r_ && std::abs(iy) <= table_r_) {
    return sectors_[static_cast<std::size_t>(iy + table_r_) * (2 * table_r_ + 1) + (ix + table_r_)];
  }
  return sectorOf(ix, iy, ix * res_, iy * res_);
}

const double* ColumnInference::kernelTable(double r) {
  if (!use_cache_) return nullptr;
  for (std::size_t l = 0; l < kernel_radii_.size(); ++l) {
    if (kernel_radii_[l] == r) return kernels_[l].data();
  }
  // The distance as the prediction always computed it: from the offsets in metres.
  std::vector<double> table(static_cast<std::size_t>(table_r_ + 1) * (table_r_ + 1));
  for (int ay = 0; ay <= table_r_; ++ay) {
    for (int ax = 0; ax <= table_r_; ++ax) {
      const double dx = ax * res_, dy = ay * res_;
      table[static_cast<std::size_t>(ay) * (table_r_ + 1) + ax] =
          sparseKernel(std::sqrt(dx * dx + dy * dy), r + 0.5 * res_);
    }
  }
  kernel_radii_.push_back(r);
  kernels_.push_back(std::move(table));
  return kernels_.back().data();
}

template <typename Out>
void ColumnInference::classify(const IndexedVoxel& u, double z_hint, Out&& out) const {
  const RobotParams& p = est_.params();
  const int n_sat = std::max(1, p.saturation_points);
  const int n_eff = (u.flags & kFlagFilled) ? n_sat : std::min<int>(u.n, n_sat);
  const bool candidate = u.surface() && std::abs(u.z - z_hint) <= p.clearance_height_m &&
                         n_eff > 0 && u.t_q != TravOcTreeNode::kNoScore;
  out(Obstacle{u.kx, u.ky, u.z},
      candidate ? Candidate{u.kx, u.ky, u.z, u.t_q, static_cast<uint16_t>(n_eff), 0, 0}
                : Candidate{},
      candidate);
}

const ColumnInference::Slice& ColumnInference::slice(int cx, int cy, int kz_lo, int kz_hi,
                                                     double z_hint) {
  uint64_t z_bits;
  std::memcpy(&z_bits, &z_hint, sizeof z_bits);
  if (z_bits != cache_z_ || slices_.size() >= kMaxCachedCells || slot_keys_.empty()) {
    slices_.clear();
    slot_keys_.assign(std::max<std::size_t>(slot_keys_.size(), 1024), kEmptySlot);
    slot_of_.resize(slot_keys_.size());
    cache_z_ = z_bits;
  }
  const uint64_t key = (static_cast<uint64_t>(VoxelIndex::cellOf(cx << VoxelIndex::kCellBits,
                                                                 cy << VoxelIndex::kCellBits))
                        << 32) |
                       (static_cast<uint64_t>(kz_lo) << 16) | static_cast<uint64_t>(kz_hi);
  int bits = __builtin_ctzll(slot_keys_.size());
  std::size_t mask = slot_keys_.size() - 1;
  std::size_t at = slotOf(key, bits);
  while (slot_keys_[at] != kEmptySlot) {
    if (slot_keys_[at] == key) return slices_[slot_of_[at]];
    at = (at + 1) & mask;
  }
  // At most half full: the table doubles before it would pass that.
  if (2 * (slices_.size() + 1) > slot_keys_.size()) {
    std::vector<uint64_t> keys(2 * slot_keys_.size(), kEmptySlot);
    std::vector<uint32_t> of(keys.size());
    mask = keys.size() - 1;
    ++bits;
    for (std::size_t i = 0; i < slot_keys_.size(); ++i) {
      if (slot_keys_[i] == kEmptySlot) continue;
      std::size_t j = slotOf(slot_keys_[i], bits);
      while (keys[j] != kEmptySlot) j = (j + 1) & mask;
      keys[j] = slot_keys_[i];
      of[j] = slot_of_[i];
    }
    slot_keys_.swap(keys);
    slot_of_.swap(of);
    at = slotOf(key, bits);
    while (slot_keys_[at] != kEmptySlot) at = (at + 1) & mask;
  }
  slot_keys_[at] = key;
  slot_of_[at] = static_cast<uint32_t>(slices_.size());
  slices_.emplace_back();
  Slice& out = slices_.back();
  index_.forEachInCell(cx, cy, kz_lo, kz_hi, [&](const IndexedVoxel& u) {
    classify(u, z_hint, [&](const Obstacle& o, const Candidate& c, bool candidate) {
      out.other.push_back(o);
      if (!candidate) return;
      if (out.cand.empty()) {
        out.x0 = out.x1 = c.kx;
        out.y0 = out.y1 = c.ky;
      }
      out.x0 = std::min<int>(out.x0, c.kx);
      out.x1 = std::max<int>(out.x1, c.kx);
      out.y0 = std::min<int>(out.y0, c.ky);
      out.y1 = std::max<int>(out.y1, c.ky);
      out.cand.push_back(c);
    });
  });
  return out;
}

void ColumnInference::gather(const octomap::OcTreeKey& ck, double r, int kz_lo, int kz_hi,
                             double z_hint) {
  const double r_foot = est_.params().footprint_radius_m;
  cand_.clear();
  obstacles_.clear();
  const auto obstacle = [&](const Obstacle& o) {
    const double dx = (static_cast<double>(o.kx) - ck[0]) * res_;
    const double dy = (static_cast<double>(o.ky) - ck[1]) * res_;
    if (dx * dx + dy * dy <= r_foot * r_foot + 1e-9) obstacles_.push_back(o);
  };
  const auto candidate = [&](Candidate c) {
    const int ix = static_cast<int>(c.kx) - ck[0], iy = static_cast<int>(c.ky) - ck[1];
    c.sector = static_cast<int8_t>(sectorAt(ix, iy));
    cand_.push_back(c);
  };
  if (!use_cache_) {
    index_.forEachInDisc(ck[0], ck[1], r / res_, kz_lo, kz_hi, [&](const IndexedVoxel& u) {
      classify(u, z_hint, [&](const Obstacle& o, const Candidate& c, bool is_candidate) {
        obstacle(o);
        if (is_candidate) candidate(c);
      });
    });
    return;
  }
  // The same voxels in the same order as the index's: cells by (cy, cx), each in its own order.
  if (kz_hi < kz_lo) return;
  const int lo = std::clamp(kz_lo, 0, 65535), hi = std::min(kz_hi, 65535);
  if (hi < lo) return;
  const Disc disc(ck[0], ck[1], r / res_);
  // The tables reach past the largest disc: every candidate's offset is in them.
  if (disc.r > table_r_) throw std::logic_error("ColumnInference: a disc wider than its tables");
  const int w = 2 * table_r_ + 1;
  const int8_t* sectors = sectors_.data() + static_cast<std::ptrdiff_t>(table_r_) * w + table_r_;
  const double foot_vox = r_foot / res_ + 1.0;
  const double foot_r2 = foot_vox * foot_vox;
  for (int cy = disc.y0 >> VoxelIndex::kCellBits; cy <= (disc.y1 >> VoxelIndex::kCellBits); ++cy) {
    for (int cx = disc.cx0; cx <= disc.cx1; ++cx) {
      const Slice& s = slice(cx, cy, lo, hi, z_hint);
      // Obstacles lie in the footprint: only the cells that meet it can hold one.
      const int nx = std::clamp(static_cast<int>(ck[0]), cx << VoxelIndex::kCellBits,
                                (cx << VoxelIndex::kCellBits) + 7) -
                     ck[0];
      const int ny = std::clamp(static_cast<int>(ck[1]), cy << VoxelIndex::kCellBits,
                                (cy << VoxelIndex::kCellBits) + 7) -
                     ck[1];
      if (nx * nx + ny * ny <= foot_r2) {
        for (const Obstacle& o : s.other) {
          if (disc.holds(o.kx, o.ky)) obstacle(o);
        }
      }
      // The candidates' bounds beyond the disc: none of them is in it (a corner of the square).
      if (s.cand.empty()) continue;
      {
        const int nx_c = std::clamp(static_cast<int>(ck[0]), s.x0, s.x1) - ck[0];
        const int ny_c = std::clamp(static_cast<int>(ck[1]), s.y0, s.y1) - ck[1];
        if (nx_c * nx_c + ny_c * ny_c > disc.r2i) continue;
      }
      // A cell wholly inside the disc needs no test per voxel.
      const int fx = std::max(std::abs((cx << VoxelIndex::kCellBits) - ck[0]),
                              std::abs((cx << VoxelIndex::kCellBits) + 7 - ck[0]));
      const int fy = std::max(std::abs((cy << VoxelIndex::kCellBits) - ck[1]),
                              std::abs((cy << VoxelIndex::kCellBits) + 7 - ck[1]));
      const bool inside = fx * fx + fy * fy <= disc.r2i && fy <= disc.r && fx <= disc.r;
      // Written through a pointer: push_back reloaded the vector's end at every candidate.
      const std::size_t base = cand_.size();
      cand_.resize(base + s.cand.size());
      Candidate* out = cand_.data() + base;
      for (const Candidate& c : s.cand) {
        const int ix = static_cast<int>(c.kx) - ck[0], iy = static_cast<int>(c.ky) - ck[1];
        const int d2 = ix * ix + iy * iy;
        // Disc::holds is its distance test for any column of the key space.
        if (!inside && d2 > disc.r2i) continue;
        *out = c;
        out->sector = sectors[static_cast<std::ptrdiff_t>(iy) * w + ix];
        out->level = level_by_d2_[static_cast<std::size_t>(d2)];
        ++out;
      }
      cand_.resize(static_cast<std::size_t>(out - cand_.data()));
    }
  }
}

bool ColumnInference::mightSurround(int qx0, int qx1, int qy0, int qy1, double r_max, int kz_lo,
                                    int kz_hi, double z_hint) {
  if (kz_hi < kz_lo) return false;
  const int lo = std::clamp(kz_lo, 0, 65535), hi = std::min(kz_hi, 65535);
  if (hi < lo) return false;
  const int r2i = VoxelIndex::discD2(r_max / res_);
  const int r = VoxelIndex::isqrt(r2i);
  const int cx0 = std::max(0, qx0 - r) >> VoxelIndex::kCellBits;
  const int cx1 = std::min(65535, qx1 + r) >> VoxelIndex::kCellBits;
  const int cy0 = std::max(0, qy0 - r) >> VoxelIndex::kCellBits;
  const int cy1 = std::min(65535, qy1 + r) >> VoxelIndex::kCellBits;
  std::array<bool, 8> possible{};
  std::size_t count = 0;
  for (int cy = cy0; cy <= cy1; ++cy) {
    for (int cx = cx0; cx <= cx1; ++cx) {
      const Slice& s = slice(cx, cy, lo, hi, z_hint);
      if (s.cand.empty()) continue;
      // The offsets from any query column to any candidate of the cell.
      const int x0 = s.x0 - qx1, x1 = s.x1 - qx0, y0 = s.y0 - qy1, y1 = s.y1 - qy0;
      const int nx = std::clamp(0, x0, x1), ny = std::clamp(0, y0, y1);
      if (nx * nx + ny * ny > r2i) continue;  // no candidate of the cell in any column's disc
      count += s.cand.size();
      markSectors(x0, x1, y0, y1, possible);
      // Both tests only become true as cells are added: the rest cannot change the answer.
      if (count >= static_cast<std::size_t>(est_.params().min_support_voxels) &&
          std::count(possible.begin(), possible.end(), false) <= 1) {
        return true;
      }
    }
  }
  return count >= static_cast<std::size_t>(est_.params().min_support_voxels) &&
         std::count(possible.begin(), possible.end(), false) <= 1;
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

bool ColumnInference::grow(const octomap::OcTreeKey& ck, double& r, double r_max, double z_hint) {
  // The radii past r that the support grows through. Their discs are nested, so a candidate
  // belongs to the discs from the first that holds it on; support() at every radius then takes
  // two passes over the largest disc: the nearest height to z_hint (the first of equally near
  // ones in the index's order), then the count and the sectors in its band.
  constexpr int kMaxLevels = 32;
  std::array<double, kMaxLevels> radii;
  std::array<Disc, kMaxLevels> discs;
  int levels = 0;
  for (double q = r; q < r_max - 1e-9 && levels < kMaxLevels;) {
    q = std::min(2.0 * q, r_max);
    radii[levels] = q;
    discs[levels] = Disc(ck[0], ck[1], q / res_);
    ++levels;
  }
  if (levels == 0) return false;
  // Per radius, the nearest candidate among those that first enter its disc: (dz, position).
  std::array<double, kMaxLevels> near_dz;
  std::array<std::size_t, kMaxLevels> near_at;
  near_dz.fill(std::numeric_limits<double>::infinity());
  near_at.fill(cand_.size());
  const bool levels_given = use_cache_ && r == r_first_;  // the gather's, from the same discs
  for (std::size_t i = 0; i < cand_.size(); ++i) {
    Candidate& c = cand_[i];
    int l = 0;
    if (levels_given) {
      l = std::min<int>(c.level, levels);
    } else {
      // The first disc by distance alone, then the full test (the same, see Disc::holds).
      const int ix = static_cast<int>(c.kx) - ck[0], iy = static_cast<int>(c.ky) - ck[1];
      const int d2 = ix * ix + iy * iy;
      while (l < levels && d2 > discs[l].r2i) ++l;
      while (l < levels && !discs[l].holds(c.kx, c.ky)) ++l;
    }
    c.level = static_cast<uint8_t>(l);  // the passes below read it: never past `levels`
    if (l == levels) continue;
    const double dz = std::abs(c.z - z_hint);
    if (near_at[l] == cand_.size() || dz < near_dz[l]) {
      near_dz[l] = dz;
      near_at[l] = i;
    }
  }
  std::array<double, kMaxLevels> z_ref;
  std::size_t at = cand_.size();
  double dz_at = 0;
  for (int l = 0; l < levels; ++l) {
    if (near_at[l] != cand_.size() &&
        (at == cand_.size() || near_dz[l] < dz_at || (near_dz[l] == dz_at && near_at[l] < at))) {
      at = near_at[l];
      dz_at = near_dz[l];
    }
    z_ref[l] = at == cand_.size() ? 0.0 : cand_[at].z;
  }
  const double band = est_.params().neighbour_band_m;
  // Where the nearest height stays the same from a radius on, a candidate entering there is
  // tested once and counted for all of them (a running sum below).
  std::array<bool, kMaxLevels> same_on;
  same_on[levels - 1] = true;
  for (int l = levels - 2; l >= 0; --l) same_on[l] = same_on[l + 1] && z_ref[l] == z_ref[l + 1];
  std::array<int, kMaxLevels> count{}, enter_count{};
  std::array<unsigned, kMaxLevels> sectors{}, enter_sectors{};
  for (std::size_t i = 0; i < cand_.size(); ++i) {
    const Candidate& c = cand_[i];
    const double z = c.z;
    const int first = c.level;
    if (first == levels) continue;
    if (same_on[first]) {
      const bool in = std::abs(z - z_ref[first]) <= band;
      enter_count[first] += in;
      enter_sectors[first] |= static_cast<unsigned>(in) << c.sector;
      continue;
    }
    for (int l = first; l < levels; ++l) {
      const bool in = std::abs(z - z_ref[l]) <= band;
      count[l] += in;
      sectors[l] |= static_cast<unsigned>(in) << c.sector;
    }
  }
  int run_count = 0;
  unsigned run_sectors = 0;
  for (int l = 0; l < levels; ++l) {
    run_count += enter_count[l];
    run_sectors |= enter_sectors[l];
    count[l] += run_count;
    sectors[l] |= run_sectors;
  }
  for (int l = 0; l < levels; ++l) {
    if (__builtin_popcount(sectors[l]) < 7 || count[l] < est_.params().min_support_voxels) {
      continue;
    }
    r = radii[l];
    sup_.clear();
    for (std::size_t i = 0; i < cand_.size(); ++i) {
      if (cand_[i].level <= l && std::abs(cand_[i].z - z_ref[l]) <= band) {
        sup_.push_back(&cand_[i]);
      }
    }
    return true;
  }
  return false;
}

std::pair<int, int> ColumnInference::readLevels(double z_hint, double resolution,
                                                double clearance_m) {
  return {levelOf(z_hint - clearance_m, resolution) - 1,
          levelOf(z_hint + 2 * clearance_m, resolution) + 1};
}

VoxelAnswer ColumnInference::infer(const octomap::OcTreeKey& ck, double z_hint, double resolution) {
  VoxelAnswer a;
  const RobotParams& p = est_.params();
  const double clearance = p.clearance_height_m;
  const double r_foot = p.footprint_radius_m;
  const double r_max = est_.readRadiusVoxels() * res_;
  const std::pair<int, int> levels = readLevels(z_hint, resolution, clearance);
  const int kz_lo = levels.first, kz_hi = levels.second;

  // The support grows from the footprint, doubling up to the largest radius, until it surrounds
  // the column. The footprint is read on its own (most predictions end there); the larger radii
  // filter one read of the largest disc.
  double r = std::min(r_foot, r_max);
  if (use_cache_) {
    // Points off the map lie together: first the test for every column of the query's cell at
    // once (the offsets from the whole cell), kept for the next query in the same cell.
    const int cx = ck[0] >> VoxelIndex::kCellBits, cy = ck[1] >> VoxelIndex::kCellBits;
    const uint64_t cell = VoxelIndex::cellOf(ck[0], ck[1]);
    uint64_t z_bits;
    std::memcpy(&z_bits, &z_hint, sizeof z_bits);
    const uint64_t window =
        (static_cast<uint64_t>(static_cast<uint32_t>(kz_lo)) << 32) | static_cast<uint32_t>(kz_hi);
    if (!block_known_ || cell != block_cell_ || z_bits != block_z_ || window != block_kz_) {
      block_might_ = mightSurround(cx << VoxelIndex::kCellBits, (cx << VoxelIndex::kCellBits) + 7,
                                   cy << VoxelIndex::kCellBits, (cy << VoxelIndex::kCellBits) + 7,
                                   r_max, kz_lo, kz_hi, z_hint);
      block_cell_ = cell;
      block_z_ = z_bits;
      block_kz_ = window;
      block_known_ = true;
    }
    if (!block_might_ || !mightSurround(ck[0], ck[0], ck[1], ck[1], r_max, kz_lo, kz_hi, z_hint)) {
      return a;
    }
  }
  gather(ck, r, kz_lo, kz_hi, z_hint);
  bool ok = support(ck, r, z_hint);
  if (!ok && r < r_max - 1e-9) {
    gather(ck, r_max, kz_lo, kz_hi, z_hint);
    ok = grow(ck, r, r_max, z_hint);
  }
  if (!ok) return a;

  // The kernel-weighted plane gives the ground height; the kernel-weighted mean of the
  // surrounding scores is the prediction, their spread adds to its variance.
  PlaneFitAccumulator acc;
  double sk = 0, skt = 0, W = 0;
  const double area_scale = res_ * res_ / 0.01;
  // Kernel and score per support, each computed once (the same divisions as ever).
  std::vector<double>& kern = kernel_;
  std::vector<double>& score = scores_;
  kern.clear();
  score.clear();
  const int n_sat = std::max(1, p.saturation_points);
  if (static_cast<int>(count_weights_.size()) != n_sat + 1) {
    count_weights_.resize(static_cast<std::size_t>(n_sat) + 1);
    for (int n = 0; n <= n_sat; ++n) count_weights_[n] = static_cast<double>(n) / n_sat;
  }
  const double* table = kernelTable(r);
  for (const Candidate* c : sup_) {
    const double dx = (static_cast<double>(c->kx) - ck[0]) * res_;
    const double dy = (static_cast<double>(c->ky) - ck[1]) * res_;
    const int ax = std::abs(static_cast<int>(c->kx) - ck[0]);
    const int ay = std::abs(static_cast<int>(c->ky) - ck[1]);
    const double kd = table && ax <= table_r_ && ay <= table_r_
                          ? table[static_cast<std::size_t>(ay) * (table_r_ + 1) + ax]
                          : sparseKernel(std::sqrt(dx * dx + dy * dy), r + 0.5 * res_);
    const double k = kd * count_weights_[c->n_eff];
    const double t_c = TravOcTreeNode::dequantiseScore(c->t_q);
    kern.push_back(k);
    score.push_back(t_c);
    acc.add(Eigen::Vector3d(dx, dy, c->z), k);
    sk += k;
    skt += k * t_c;
    W += k * area_scale;
  }
  PlaneFit fit;
  if (!(sk > 0) || !acc.solve(fit) || !fit.wellConditioned(kWellConditioned)) return a;
  const double t_mean = skt / sk;
  double spread = 0;
  for (std::size_t i = 0; i < sup_.size(); ++i) {
    const double dt = score[i] - t_mean;
    spread += kern[i] * dt * dt;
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
  const int kz = levelOf(z_pred, resolution);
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
