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
  // The columns to watch: the drop columns of the drop-only cells. A drop is seen below the
  // step limit under the cell, so a ray higher than the highest cell's band is of no use.
  const double step = truth.robot().step_critical_m;
  const std::size_t n_columns = static_cast<std::size_t>(truth.width()) * truth.rows();
  watched_.assign(n_columns, 0);
  lowest_free_.assign(n_columns, std::numeric_limits<float>::infinity());
  const double inf = std::numeric_limits<double>::infinity();
  watch_lo_ = Eigen::Vector3d(inf, inf, -inf);
  watch_hi_ = Eigen::Vector3d(-inf, -inf, -inf);
  const auto& cells = truth.cells();
  for (std::size_t q = 0; q < cells.size(); ++q) {
    if (!cells[q].drop_only) continue;
    for (const int* k = truth.dropColumnsBegin(q); k != truth.dropColumnsEnd(q); ++k) {
      const std::size_t kk = static_cast<std::size_t>(*k);
      watched_[kk] = 1;
      const double x0 = (truth.ix0() + static_cast<int>(kk % truth.width())) * res_;
      const double y0 = (truth.iy0() + static_cast<int>(kk / truth.width())) * res_;
      watch_lo_.x() = std::min(watch_lo_.x(), x0);
      watch_lo_.y() = std::min(watch_lo_.y(), y0);
      watch_hi_.x() = std::max(watch_hi_.x(), x0 + res_);
      watch_hi_.y() = std::max(watch_hi_.y(), y0 + res_);
      watch_hi_.z() = std::max(watch_hi_.z(), cells[q].z - step);
      any_watch_ = true;
    }
  }
  blocks_x_ = (truth.width() + kBlock - 1) / kBlock;
  blocks_y_ = (truth.rows() + kBlock - 1) / kBlock;
  block_watched_.assign(static_cast<std::size_t>(blocks_x_) * blocks_y_, 0);
  for (std::size_t k = 0; k < n_columns; ++k) {
    if (!watched_[k]) continue;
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
  // Clip to the watched bounds (no floor: -inf clips nothing), then walk the columns the
  // segment crosses (2D DDA).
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
    if (k >= 0 && watched_[static_cast<std::size_t>(k)]) {
      const double za = o.z() + t_in * d.z(), zb = o.z() + t_out * d.z();
      float& lowest = lowest_free_[static_cast<std::size_t>(k)];
      lowest = std::min(lowest, static_cast<float>(std::min(za, zb)));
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
  // Free space lower than the step limit under the cell, in a column of its footprint without
  // ground: ground the robot could step onto there would have stopped the ray, so the map can
  // hold that there is none. A ray at the cell's own height (over a deck's edge from the deck)
  // shows no more than one over flat ground between two rings.
  const double step = truth_.robot().step_critical_m;
  const auto& cells = truth_.cells();
  for (std::size_t q = 0; q < cells.size(); ++q) {
    if (!cells[q].drop_only) continue;
    const double below = cells[q].z - step;
    for (const int* k = truth_.dropColumnsBegin(q); k != truth_.dropColumnsEnd(q); ++k) {
      if (lowest_free_[static_cast<std::size_t>(*k)] < below) {
        truth_.markDropSeen(q);
        break;
      }
    }
  }
}

}  // namespace octotrav::scenarios
