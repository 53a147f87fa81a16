#include "scenarios/GroundTruth.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "octree_trav/PlaneFit.h"
#include "octree_trav/SparseKernel.h"

namespace octotrav::scenarios {

namespace {
constexpr double kWellConditioned = 0.04;  // the estimator's: an area, not a line
constexpr double kMinSupport = 0.5;        // share of the footprint that must be ground
const std::vector<float> kNoTops;
}  // namespace

GroundTruth::GroundTruth(const Scene& scene, const RobotParams& robot, double resolution,
                         const std::function<bool(double, double)>& in_scope)
    : p_(robot), res_(resolution) {
  const Aabb b = scene.solids->bounds();
  const int margin = static_cast<int>(std::ceil(p_.footprint_radius_m / res_)) + 2;
  ix0_ = static_cast<int>(std::floor(b.lo.x() / res_)) - margin;
  iy0_ = static_cast<int>(std::floor(b.lo.y() / res_)) - margin;
  nx_ = static_cast<int>(std::floor(b.hi.x() / res_)) + margin - ix0_ + 1;
  ny_ = static_cast<int>(std::floor(b.hi.y() / res_)) + margin - iy0_ + 1;

  const double r_vox = p_.footprint_radius_m / res_;
  const int rr = static_cast<int>(std::ceil(r_vox));
  for (int dy = -rr; dy <= rr; ++dy) {
    for (int dx = -rr; dx <= rr; ++dx) {
      if (dx * dx + dy * dy <= r_vox * r_vox + 1e-9) footprint_.emplace_back(dx, dy);
    }
  }

  // Which columns are needed: those in scope, and their footprints and neighbours.
  std::vector<uint8_t> scoped(static_cast<std::size_t>(nx_) * ny_, 0);
  std::vector<uint8_t> needed(scoped.size(), 0);
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) {
      const double x = (ix0_ + i + 0.5) * res_, y = (iy0_ + j + 0.5) * res_;
      if (i < margin || j < margin || i >= nx_ - margin || j >= ny_ - margin) continue;
      if (!in_scope(x, y)) continue;
      scoped[columnIndex(ix0_ + i, iy0_ + j)] = 1;
      for (int dy = -rr - 1; dy <= rr + 1; ++dy) {
        for (int dx = -rr - 1; dx <= rr + 1; ++dx) {
          needed[static_cast<std::size_t>(j + dy) * nx_ + (i + dx)] = 1;
        }
      }
    }
  }
  columns_.resize(scoped.size());
  tops_.resize(scoped.size());
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * nx_ + i;
      if (!needed[k]) continue;
      const double x = (ix0_ + i + 0.5) * res_, y = (iy0_ + j + 0.5) * res_;
      for (const auto& iv : scene.solids->columnIntervals(x, y)) {
        columns_[k].emplace_back(static_cast<float>(iv.x()), static_cast<float>(iv.y()));
        tops_[k].push_back(static_cast<float>(iv.y()));
      }
    }
  }

  // The cells: every top of every scoped column.
  std::unordered_map<uint64_t, std::size_t> by_top;  // (column, top index) -> cell
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * nx_ + i;
      if (!scoped[k]) continue;
      for (std::size_t q = 0; q < tops_[k].size(); ++q) {
        TruthCell c;
        c.ix = ix0_ + i;
        c.iy = iy0_ + j;
        c.x = (c.ix + 0.5) * res_;
        c.y = (c.iy + 0.5) * res_;
        c.z = tops_[k][q];
        c.tops_in_column = static_cast<int>(tops_[k].size());
        for (std::size_t l = 0; l < scene.levels.size(); ++l) {
          if (c.z >= scene.levels[l].z_min && c.z < scene.levels[l].z_max) {
            c.level = static_cast<int>(l);
            break;
          }
        }
        c.t = static_cast<float>(evaluate(c));
        c.state = c.t < p_.t_threshold ? TravState::kTraversable : TravState::kNonTraversable;
        by_top[(static_cast<uint64_t>(k) << 8) | q] = cells_.size();
        cells_.push_back(c);
      }
    }
  }

  // Borders: a neighbour column with a different truth, or with no ground within the band (the
  // surface ends there). Neighbours outside the scope count as unknown, not as borders.
  const double band = p_.neighbour_band_m;
  for (TruthCell& c : cells_) {
    for (int dy = -1; dy <= 1 && !c.border; ++dy) {
      for (int dx = -1; dx <= 1 && !c.border; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int k = columnIndex(c.ix + dx, c.iy + dy);
        if (k < 0) continue;
        const auto& tops = tops_[k];
        int best = -1;
        double best_d = band;
        for (std::size_t q = 0; q < tops.size(); ++q) {
          const double d = std::abs(tops[q] - c.z);
          if (d <= best_d) {
            best_d = d;
            best = static_cast<int>(q);
          }
        }
        if (best < 0) {
          c.border = true;
          continue;
        }
        auto it = by_top.find((static_cast<uint64_t>(k) << 8) | static_cast<uint64_t>(best));
        if (it != by_top.end() && cells_[it->second].state != c.state) c.border = true;
      }
    }
  }
}

int GroundTruth::columnIndex(int ix, int iy) const {
  const int i = ix - ix0_, j = iy - iy0_;
  if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return -1;
  return j * nx_ + i;
}

const std::vector<float>& GroundTruth::tops(int ix, int iy) const {
  const int k = columnIndex(ix, iy);
  return k < 0 ? kNoTops : tops_[k];
}

std::size_t GroundTruth::borderCells() const {
  return static_cast<std::size_t>(
      std::count_if(cells_.begin(), cells_.end(), [](const TruthCell& c) { return c.border; }));
}

double GroundTruth::evaluate(TruthCell& c) const {
  const double z0 = c.z;
  const double band = p_.neighbour_band_m;
  const double h_crit = p_.step_critical_m;
  const double clearance = p_.clearance_height_m;
  const double r = p_.footprint_radius_m;
  const double tan_s = std::tan(p_.slope_critical_rad);
  PlaneFitAccumulator acc;
  double h = 0.0;
  int supported = 0;
  bool blocked = false;
  for (const Eigen::Vector2i& off : footprint_) {
    const int k = columnIndex(c.ix + off.x(), c.iy + off.y());
    if (k < 0) continue;
    const double dx = off.x() * res_, dy = off.y() * res_;
    const double d = std::sqrt(dx * dx + dy * dy);
    bool ground = false;
    for (const Eigen::Vector2f& iv : columns_[k]) {
      const double dz = iv.y() - z0;
      if (std::abs(dz) <= band) {
        ground = true;
        acc.add(Eigen::Vector3d(dx, dy, dz), sparseKernel(d, r + 0.5 * res_));
        h = std::max(h, std::abs(dz) - d * tan_s);
      }
      // Solid between the step limit and the clearance height above the point.
      if (iv.y() > z0 + h_crit + 1e-6 && iv.x() <= z0 + clearance) blocked = true;
    }
    if (ground) ++supported;
  }
  c.blocked = blocked;
  c.support = static_cast<float>(supported) / static_cast<float>(footprint_.size());
  PlaneFit fit;
  const bool ok = acc.count() >= p_.min_support_voxels && acc.solve(fit) &&
                  fit.wellConditioned(kWellConditioned);
  if (!ok) return 1.0;
  c.step_m = static_cast<float>(h);
  c.slope_rad = static_cast<float>(fit.slope());
  c.roughness_m = static_cast<float>(fit.roughness());
  if (blocked || c.support < kMinSupport || h >= h_crit || fit.slope() >= p_.slope_critical_rad ||
      fit.roughness() >= p_.roughness_critical_m) {
    return 1.0;
  }
  const double t = p_.weight_step * h / h_crit +
                   p_.weight_slope * fit.slope() / p_.slope_critical_rad +
                   p_.weight_roughness * fit.roughness() / p_.roughness_critical_m;
  return std::clamp(t, 0.0, 1.0);
}

}  // namespace octotrav::scenarios
