#include "scenarios/TruthObserver.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace octotrav::scenarios {

namespace {
// A ray's end lies on a solid's face to within rounding; farther than this from a column's top
// it hit a side or an underside.
constexpr double kOnTop = 1e-6;
}  // namespace

TruthObserver::TruthObserver(GroundTruth& truth, const SolidBvh& solids, double max_range_m)
    : truth_(truth), solids_(solids), max_range_(max_range_m), res_(truth.resolution()) {
  // The bands to watch, per column: one per distinct height of the drop-only cells whose
  // footprint has that column without ground.
  const double step = truth.robot().step_critical_m;
  const std::size_t n_columns = static_cast<std::size_t>(truth.width()) * truth.rows();
  std::vector<std::vector<float>> heights(n_columns);
  const auto& cells = truth.cells();
  for (std::size_t q = 0; q < cells.size(); ++q) {
    if (!cells[q].drop_only) continue;
    for (const int* k = truth.dropColumnsBegin(q); k != truth.dropColumnsEnd(q); ++k) {
      heights[static_cast<std::size_t>(*k)].push_back(static_cast<float>(cells[q].z));
    }
  }
  watch_lo_ = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  watch_hi_ = -watch_lo_;
  watch_begin_.assign(n_columns + 1, 0);
  for (std::size_t k = 0; k < n_columns; ++k) {
    watch_begin_[k] = static_cast<uint32_t>(watches_.size());
    auto& h = heights[k];
    if (h.empty()) continue;
    std::sort(h.begin(), h.end());
    h.erase(std::unique(h.begin(), h.end()), h.end());
    const double x0 = (truth.ix0() + static_cast<int>(k % truth.width())) * res_;
    const double y0 = (truth.iy0() + static_cast<int>(k / truth.width())) * res_;
    for (float z : h) {
      watches_.push_back({z, static_cast<float>(z - step), static_cast<float>(z + step), 0});
      watch_lo_ = watch_lo_.cwiseMin(Eigen::Vector3d(x0, y0, z - step));
      watch_hi_ = watch_hi_.cwiseMax(Eigen::Vector3d(x0 + res_, y0 + res_, z + step));
      any_watch_ = true;
    }
  }
  watch_begin_[n_columns] = static_cast<uint32_t>(watches_.size());
  blocks_x_ = (truth.width() + kBlock - 1) / kBlock;
  blocks_y_ = (truth.rows() + kBlock - 1) / kBlock;
  block_watched_.assign(static_cast<std::size_t>(blocks_x_) * blocks_y_, 0);
  for (std::size_t k = 0; k < n_columns; ++k) {
    if (watch_begin_[k] == watch_begin_[k + 1]) continue;
    const int i = static_cast<int>(k % truth.width()), j = static_cast<int>(k / truth.width());
    block_watched_[static_cast<std::size_t>(j / kBlock) * blocks_x_ + i / kBlock] = 1;
  }
}

void TruthObserver::ray(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_hit) {
  if (t_hit < 0) return;
  if (t_hit <= max_range_) groundHit(o + t_hit * d);
  if (any_watch_) freeSegment(o, d, std::min(t_hit, max_range_));
}

void TruthObserver::groundHit(const Eigen::Vector3d& p) {
  const int k = truth_.columnIndex(static_cast<int>(std::floor(p.x() / res_)),
                                   static_cast<int>(std::floor(p.y() / res_)));
  if (k < 0) return;
  // The column's cell nearest to the hit: a top sloped within the column differs from its
  // height at the centre by less than this (a slope of 50 deg over half a diagonal).
  const double sloped = 0.85 * res_;
  const std::size_t first = truth_.firstCell(k), count = truth_.cellCount(k);
  long best = -1;
  double best_d = sloped;
  for (std::size_t q = first; q < first + count; ++q) {
    const double dz = std::abs(truth_.cells()[q].z - p.z());
    if (dz <= best_d) {
      best_d = dz;
      best = static_cast<long>(q);
    }
  }
  if (best < 0 || truth_.cells()[static_cast<std::size_t>(best)].ground_seen) return;
  const double on_top = kOnTop * std::max(1.0, std::abs(p.z()));
  // Only a top face is ground seen: a ray that ends on a side or an underside saw no ground.
  // At the top's own height it is the top (a side reaches it only at its edge); elsewhere the
  // solids say whether a top passes through the hit.
  bool top = best_d <= on_top;
  if (!top) {
    for (const ColumnSpan& s : solids_.columnSpans(p.x(), p.y())) {
      top = top || std::abs(s.hi - p.z()) <= on_top;
    }
  }
  if (top) truth_.markGroundSeen(static_cast<std::size_t>(best));
}

void TruthObserver::freeSegment(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double length) {
  // Clip to the watched bounds, then walk the columns the segment crosses (2D DDA).
  double t0 = 0, t1 = length;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-15) {
      if (o[a] < watch_lo_[a] || o[a] > watch_hi_[a]) return;
      continue;
    }
    double ta = (watch_lo_[a] - o[a]) / d[a], tb = (watch_hi_[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 >= t1) return;
  }
  const int sx = d.x() > 0 ? 1 : -1, sy = d.y() > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const bool moves_x = std::abs(d.x()) > 1e-15, moves_y = std::abs(d.y()) > 1e-15;
  const double dtx = moves_x ? res_ / std::abs(d.x()) : inf;
  const double dty = moves_y ? res_ / std::abs(d.y()) : inf;
  // The column holding the point at t, and the parameters of the next column borders.
  int ix = 0, iy = 0;
  double tx = inf, ty = inf;
  auto enter = [&](double t) {
    const Eigen::Vector3d p = o + t * d;
    ix = static_cast<int>(std::floor(p.x() / res_));
    iy = static_cast<int>(std::floor(p.y() / res_));
    tx = moves_x ? t + ((sx > 0 ? (ix + 1) * res_ : ix * res_) - p.x()) / d.x() : inf;
    ty = moves_y ? t + ((sy > 0 ? (iy + 1) * res_ : iy * res_) - p.y()) / d.y() : inf;
  };
  enter(t0);
  double t_in = t0;
  while (t_in < t1) {
    const int bi = (ix - truth_.ix0()) / kBlock, bj = (iy - truth_.iy0()) / kBlock;
    const bool in_grid =
        ix >= truth_.ix0() && iy >= truth_.iy0() && bi < blocks_x_ && bj < blocks_y_;
    // The clipped segment lies inside the grid; leaving it (by rounding) ends the walk.
    if (!in_grid) break;
    if (!block_watched_[static_cast<std::size_t>(bj) * blocks_x_ + bi]) {
      // Leave the block at once: the nearer of its far borders along the ray.
      const double bx0 = (truth_.ix0() + bi * kBlock) * res_;
      const double by0 = (truth_.iy0() + bj * kBlock) * res_;
      const double ex = moves_x ? ((sx > 0 ? bx0 + kBlock * res_ : bx0) - o.x()) / d.x() : inf;
      const double ey = moves_y ? ((sy > 0 ? by0 + kBlock * res_ : by0) - o.y()) / d.y() : inf;
      const double t_next = std::min(ex, ey);
      if (t_next > t_in) {
        t_in = t_next;
        if (t_in < t1) enter(t_in + 1e-9);
        continue;
      }
      // On a border already (rounding): fall through to one column's step.
    }
    const double t_out = std::min({tx, ty, t1});
    const int k = truth_.columnIndex(ix, iy);
    if (k >= 0 && watch_begin_[k] != watch_begin_[k + 1]) {
      const double za = o.z() + t_in * d.z(), zb = o.z() + t_out * d.z();
      const double lo = std::min(za, zb), hi = std::max(za, zb);
      for (uint32_t w = watch_begin_[k]; w < watch_begin_[k + 1]; ++w) {
        if (hi >= watches_[w].z_lo && lo <= watches_[w].z_hi) watches_[w].seen = 1;
      }
    }
    if (tx < ty) {
      ix += sx;
      tx += dtx;
    } else {
      iy += sy;
      ty += dty;
    }
    t_in = t_out;
  }
}

void TruthObserver::finish() {
  const auto& cells = truth_.cells();
  for (std::size_t q = 0; q < cells.size(); ++q) {
    if (!cells[q].drop_only) continue;
    const float z = static_cast<float>(cells[q].z);
    for (const int* k = truth_.dropColumnsBegin(q); k != truth_.dropColumnsEnd(q); ++k) {
      bool seen = false;
      for (uint32_t w = watch_begin_[*k]; w < watch_begin_[*k + 1]; ++w) {
        if (watches_[w].z == z) {  // bands are kept one per distinct height
          seen = watches_[w].seen != 0;
          break;
        }
      }
      if (seen) {
        truth_.markDropSeen(q);
        break;
      }
    }
  }
}

}  // namespace octotrav::scenarios
