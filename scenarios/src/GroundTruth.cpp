#include "scenarios/GroundTruth.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace octotrav::scenarios {

namespace {
// A plane needs an area of ground under it, not a line: the middle eigenvalue of the samples'
// covariance at least this share of the largest (a strip one column wide has about 0).
constexpr double kAreaNotLine = 0.01;
// Heights are kept as float (a few 1e-7 m at a few metres): a face of exactly h* (a riser of
// 0.2 m) must reach the step limit whichever way its two tops were rounded.
constexpr double kHeightRounding = 1e-5;
// The corners of a column's square are sampled this share of the resolution inside it: an edge
// of the geometry on a column border (mm lengths on a 5 cm grid) belongs to one column only.
constexpr double kCornerInset = 1e-4;
const std::vector<float> kNoTops;

struct PlaneOfGround {
  bool ok = false;
  double slope = 0, roughness = 0;
};

// Least-squares plane through height samples (x, y, z): the normal is the eigenvector of the
// smallest eigenvalue of their covariance, the roughness the RMS distance to the plane.
PlaneOfGround fitPlane(const std::vector<Eigen::Vector3d>& pts) {
  PlaneOfGround out;
  if (pts.size() < 3) return out;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
  cov /= static_cast<double>(pts.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d ev = eig.eigenvalues();  // ascending
  if (!(ev[1] > kAreaNotLine * ev[2])) return out;
  const Eigen::Vector3d n = eig.eigenvectors().col(0);
  out.ok = true;
  out.slope = std::acos(std::min(1.0, std::abs(n.z())));
  out.roughness = std::sqrt(std::max(0.0, ev[0]));
  return out;
}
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
  const std::size_t n_columns = static_cast<std::size_t>(nx_) * ny_;
  std::vector<uint8_t> scoped(n_columns, 0), needed(n_columns, 0);
  for (int j = margin; j < ny_ - margin; ++j) {
    for (int i = margin; i < nx_ - margin; ++i) {
      if (!in_scope((ix0_ + i + 0.5) * res_, (iy0_ + j + 0.5) * res_)) continue;
      scoped[static_cast<std::size_t>(j) * nx_ + i] = 1;
      for (int dy = -rr - 1; dy <= rr + 1; ++dy) {
        for (int dx = -rr - 1; dx <= rr + 1; ++dx) {
          needed[static_cast<std::size_t>(j + dy) * nx_ + (i + dx)] = 1;
        }
      }
    }
  }
  columns_.resize(n_columns);
  tops_.resize(n_columns);
  square_tops_.resize(n_columns);
  std::vector<std::vector<SurfaceKind>> top_surface(n_columns);
  const double inset = kCornerInset * res_;
  for (std::size_t k = 0; k < n_columns; ++k) {
    if (!needed[k]) continue;
    const int i = static_cast<int>(k % nx_), j = static_cast<int>(k / nx_);
    const double x = (ix0_ + i + 0.5) * res_, y = (iy0_ + j + 0.5) * res_;
    for (const ColumnSpan& s : scene.solids->columnSpans(x, y)) {
      columns_[k].emplace_back(static_cast<float>(s.lo), static_cast<float>(s.hi));
      tops_[k].push_back(static_cast<float>(s.hi));
      const std::size_t solid = static_cast<std::size_t>(s.top_solid);
      top_surface[k].push_back(solid < scene.surfaces.size() ? scene.surfaces[solid]
                                                             : SurfaceKind::kFloor);
    }
    // The tops anywhere in the square, for the drop test: a voxel column holds ground when the
    // ground is anywhere in it, so an edge inside a column puts ground in it for the map.
    std::vector<float>& sq = square_tops_[k];
    sq = tops_[k];
    const double half = 0.5 * res_ - inset;
    for (const auto& [sx, sy] : {std::pair<int, int>{-1, -1}, std::pair<int, int>{1, -1},
                                 std::pair<int, int>{-1, 1}, std::pair<int, int>{1, 1}}) {
      for (const ColumnSpan& s : scene.solids->columnSpans(x + sx * half, y + sy * half)) {
        sq.push_back(static_cast<float>(s.hi));
      }
    }
    std::sort(sq.begin(), sq.end());
    sq.erase(std::unique(sq.begin(), sq.end()), sq.end());
  }

  // The cells: every top of every scoped column, column by column.
  cell_begin_.assign(n_columns + 1, 0);
  drop_begin_.push_back(0);
  std::vector<int> drops;
  for (std::size_t k = 0; k < n_columns; ++k) {
    cell_begin_[k] = cells_.size();
    if (!scoped[k]) continue;
    const int i = static_cast<int>(k % nx_), j = static_cast<int>(k / nx_);
    for (std::size_t q = 0; q < tops_[k].size(); ++q) {
      TruthCell c;
      c.ix = ix0_ + i;
      c.iy = iy0_ + j;
      c.x = (c.ix + 0.5) * res_;
      c.y = (c.iy + 0.5) * res_;
      c.z = tops_[k][q];
      c.tops_in_column = static_cast<int>(tops_[k].size());
      c.surface = c.kind = top_surface[k][q];
      for (std::size_t l = 0; l < scene.levels.size(); ++l) {
        if (c.z >= scene.levels[l].z_min && c.z < scene.levels[l].z_max) {
          c.level = static_cast<int>(l);
          break;
        }
      }
      drops.clear();
      evaluate(c, drops);
      if (c.drop_only) drop_columns_.insert(drop_columns_.end(), drops.begin(), drops.end());
      drop_begin_.push_back(static_cast<uint32_t>(drop_columns_.size()));
      cells_.push_back(c);
    }
  }
  cell_begin_[n_columns] = cells_.size();

  // The cell of column k whose ground is nearest to z within `within`, or -1.
  auto nearest = [&](int k, double z, double within) -> long {
    long best = -1;
    double best_d = within;
    for (std::size_t q = cell_begin_[k]; q < cell_begin_[k + 1]; ++q) {
      const double d = std::abs(cells_[q].z - z);
      if (d <= best_d) {
        best_d = d;
        best = static_cast<long>(q);
      }
    }
    return best;
  };

  // Floor and deck cells within the footprint radius of a hazard on their level are scored as
  // next to a hazard: there the map must find the edge of what it may answer traversable.
  std::vector<uint8_t> near(cells_.size(), 0);
  for (std::size_t q = 0; q < cells_.size(); ++q) {
    const TruthCell& c = cells_[q];
    if (c.kind != SurfaceKind::kFloor && c.kind != SurfaceKind::kDeck) continue;
    for (const Eigen::Vector2i& off : footprint_) {
      const int k = columnIndex(c.ix + off.x(), c.iy + off.y());
      if (k < 0) continue;
      for (std::size_t o = cell_begin_[k]; o < cell_begin_[k + 1] && !near[q]; ++o) {
        if (cells_[o].hazard() && std::abs(cells_[o].z - c.z) <= p_.clearance_height_m) {
          near[q] = 1;
        }
      }
      if (near[q]) break;
    }
  }
  for (std::size_t q = 0; q < cells_.size(); ++q) {
    if (near[q]) cells_[q].kind = SurfaceKind::kNearHazard;
  }

  // Borders: a neighbour column with no ground within the step limit (the surface ends) or
  // with a different truth. Neighbours outside the scope count as unknown, not as borders.
  for (TruthCell& c : cells_) {
    for (int dy = -1; dy <= 1 && !c.border; ++dy) {
      for (int dx = -1; dx <= 1 && !c.border; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int k = columnIndex(c.ix + dx, c.iy + dy);
        if (k < 0) continue;
        const auto& tops = tops_[k];
        const bool ground = std::any_of(tops.begin(), tops.end(), [&](float t) {
          return std::abs(t - c.z) <= p_.step_critical_m;
        });
        if (!ground) {
          c.border = true;
          continue;
        }
        const long o = nearest(k, c.z, p_.step_critical_m);
        if (o >= 0 && cells_[static_cast<std::size_t>(o)].state != c.state) c.border = true;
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

const int* GroundTruth::dropColumnsBegin(std::size_t cell) const {
  return drop_columns_.data() + drop_begin_[cell];
}
const int* GroundTruth::dropColumnsEnd(std::size_t cell) const {
  return drop_columns_.data() + drop_begin_[cell + 1];
}

std::size_t GroundTruth::borderCells() const {
  return static_cast<std::size_t>(
      std::count_if(cells_.begin(), cells_.end(), [](const TruthCell& c) { return c.border; }));
}

void GroundTruth::evaluate(TruthCell& c, std::vector<int>& drop_columns) const {
  const double z0 = c.z;
  const double h_crit = p_.step_critical_m;
  const double clearance = p_.clearance_height_m;
  // Between two neighbouring columns a rise steeper than the critical slope is a face.
  const double face_min = res_ * std::tan(p_.slope_critical_rad);
  constexpr float kNone = std::numeric_limits<float>::quiet_NaN();

  // The ground of each footprint column for the step and the plane: its top at the centre
  // nearest to the cell's height among those within the step limit of it. A drop is a column
  // with no such top anywhere in its square (centre and corners): the map's voxel column holds
  // ground wherever in its square the ground is, so an edge's place inside a column must not
  // decide it. Scratch kept between cells: a cell's footprint is a few hundred columns.
  thread_local std::vector<float> ground, grid;
  thread_local std::vector<uint8_t> reached;
  thread_local std::vector<int> queue;
  thread_local std::vector<Eigen::Vector3d> samples;
  ground.assign(footprint_.size(), kNone);
  samples.clear();
  bool blocked = false;
  std::size_t with_ground = 0;
  for (std::size_t f = 0; f < footprint_.size(); ++f) {
    const Eigen::Vector2i& off = footprint_[f];
    const int k = columnIndex(c.ix + off.x(), c.iy + off.y());
    double best_d = h_crit;
    for (const Eigen::Vector2f& iv : columns_[k]) {
      const double d = std::abs(iv.y() - z0);
      if (d <= best_d) {
        best_d = d;
        ground[f] = iv.y();
      }
      // A solid between the step limit and the clearance height above the cell.
      if (iv.y() > z0 + h_crit + 1e-6 && iv.x() <= z0 + clearance) blocked = true;
    }
    const bool square_ground = !std::isnan(ground[f]) ||
                               std::any_of(square_tops_[k].begin(), square_tops_[k].end(),
                                           [&](float top) { return std::abs(top - z0) <= h_crit; });
    if (!square_ground) {
      drop_columns.push_back(k);
    } else {
      ++with_ground;
    }
  }

  // Step: the tallest face between neighbouring footprint columns that both have ground.
  const int rr = static_cast<int>(std::ceil(p_.footprint_radius_m / res_));
  const int side = 2 * rr + 1;
  grid.assign(static_cast<std::size_t>(side) * side, kNone);
  for (std::size_t f = 0; f < footprint_.size(); ++f) {
    grid[static_cast<std::size_t>(footprint_[f].y() + rr) * side + (footprint_[f].x() + rr)] =
        ground[f];
  }
  auto isFace = [face_min](float a, float b) {
    return std::abs(static_cast<double>(a) - b) > face_min + 1e-9;
  };
  double h = 0.0;
  for (int j = 0; j < side; ++j) {
    for (int i = 0; i < side; ++i) {
      const float a = grid[static_cast<std::size_t>(j) * side + i];
      if (std::isnan(a)) continue;
      for (const auto& [di, dj] : {std::pair<int, int>{1, 0}, std::pair<int, int>{0, 1}}) {
        if (i + di >= side || j + dj >= side) continue;
        const float b = grid[static_cast<std::size_t>(j + dj) * side + (i + di)];
        if (std::isnan(b) || !isFace(a, b)) continue;
        h = std::max(h, std::abs(static_cast<double>(a) - b));
      }
    }
  }

  // Slope and roughness are of the ground the cell stands on: the footprint columns reached
  // from its own column without crossing a face. A step is the step term's; a plane fitted
  // across it would lean and count it twice. 4-neighbours, the pairs faces are measured on, so
  // the ground is cut exactly where the step term counts a face (a diagonal pair, res sqrt(2)
  // apart, would need a threshold of its own, and a one-column line of a kerb at 45 deg would
  // not cut it). A ramp under s* is joined at any heading: 4-neighbours differ by at most
  // res tan(s).
  reached.assign(grid.size(), 0);
  queue.clear();
  const int centre = rr * side + rr;  // the cell's own column: its ground is z0 itself
  reached[static_cast<std::size_t>(centre)] = 1;
  queue.push_back(centre);
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int q = queue[head];
    const int i = q % side, j = q / side;
    const float a = grid[static_cast<std::size_t>(q)];
    samples.emplace_back((i - rr) * res_, (j - rr) * res_, a - z0);
    for (const auto& [di, dj] : {std::pair<int, int>{1, 0}, std::pair<int, int>{-1, 0},
                                 std::pair<int, int>{0, 1}, std::pair<int, int>{0, -1}}) {
      const int ni = i + di, nj = j + dj;
      if (ni < 0 || nj < 0 || ni >= side || nj >= side) continue;
      const int n = nj * side + ni;
      const float b = grid[static_cast<std::size_t>(n)];
      if (reached[static_cast<std::size_t>(n)] || std::isnan(b) || isFace(a, b)) continue;
      reached[static_cast<std::size_t>(n)] = 1;
      queue.push_back(n);
    }
  }

  const PlaneOfGround plane = fitPlane(samples);
  c.blocked = blocked;
  c.drop = !drop_columns.empty();
  c.support = static_cast<float>(with_ground) / static_cast<float>(footprint_.size());
  c.plane_share = static_cast<float>(samples.size()) / static_cast<float>(footprint_.size());
  c.step_m = static_cast<float>(h);
  c.slope_rad = static_cast<float>(plane.slope);
  c.roughness_m = static_cast<float>(plane.roughness);
  // Equation (1) on the ground the footprint has; no plane (a strip, a post's top) is not
  // ground to stand on.
  double t_ground = 1.0;
  if (plane.ok && h < h_crit - kHeightRounding && plane.slope < p_.slope_critical_rad &&
      plane.roughness < p_.roughness_critical_m) {
    t_ground = std::clamp(p_.weight_step * h / h_crit +
                              p_.weight_slope * plane.slope / p_.slope_critical_rad +
                              p_.weight_roughness * plane.roughness / p_.roughness_critical_m,
                          0.0, 1.0);
  }
  const double t = (c.drop || blocked) ? 1.0 : t_ground;
  c.t = static_cast<float>(t);
  c.state = t < p_.t_threshold ? TravState::kTraversable : TravState::kNonTraversable;
  c.drop_only = c.drop && !blocked && t_ground < p_.t_threshold;
}

}  // namespace octotrav::scenarios
