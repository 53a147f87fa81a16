#include "octree_trav/ColumnInference.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "MapTestUtils.h"
#include "octree_trav/PlaneFit.h"
#include "octree_trav/SparseKernel.h"
#include "octree_trav/TravOcTreeNode.h"

namespace octotrav {
namespace {

// The prediction as it was first written (a regather of the disc at every radius, atan2 for
// every sector): the rule the faster ColumnInference must reproduce exactly.
VoxelAnswer referenceInfer(const TraversabilityEstimator& est, const VoxelIndex& index, double res_,
                           const octomap::OcTreeKey& ck, double z_hint, double resolution) {
  constexpr double kPi = 3.14159265358979323846;
  const RobotParams& p_ = est.params();
  VoxelAnswer a;
  struct Support {
    double dx, dy, z, d, w, t;
  };
  struct Obstacle {
    double d2, z;
  };
  const double clearance = p_.clearance_height_m;
  const int n_sat = std::max(1, p_.saturation_points);
  const double r_foot = p_.footprint_radius_m;
  const double r_max = est.readRadiusVoxels() * res_;
  const auto key_of = [&](double z) {
    return static_cast<int>(std::floor(z / resolution)) + 32768;
  };
  std::vector<Support> sup;
  std::vector<Obstacle> obstacles;
  std::array<bool, 8> covered{};
  double r = std::min(r_foot, r_max);
  for (;;) {
    std::vector<Support> cand;
    obstacles.clear();
    index.forEachInDisc(
        ck[0], ck[1], r / res_, key_of(z_hint - clearance) - 1, key_of(z_hint + 2 * clearance) + 1,
        [&](const IndexedVoxel& u) {
          const double dx = (static_cast<double>(u.kx) - ck[0]) * res_;
          const double dy = (static_cast<double>(u.ky) - ck[1]) * res_;
          const double d2 = dx * dx + dy * dy;
          if (d2 <= r_foot * r_foot + 1e-9) obstacles.push_back({d2, u.z});
          if (!u.surface() || std::abs(u.z - z_hint) > clearance) return;
          const int n_eff = (u.flags & kFlagFilled) ? n_sat : std::min<int>(u.n, n_sat);
          if (n_eff <= 0 || u.t_q == TravOcTreeNode::kNoScore) return;
          cand.push_back({dx, dy, u.z, std::sqrt(d2), static_cast<double>(n_eff) / n_sat,
                          static_cast<double>(u.t_q) / 65534.0});
        });
    sup.clear();
    covered.fill(false);
    if (!cand.empty()) {
      double z_ref = cand.front().z;
      for (const Support& c : cand)
        if (std::abs(c.z - z_hint) < std::abs(z_ref - z_hint)) z_ref = c.z;
      for (const Support& c : cand) {
        if (std::abs(c.z - z_ref) > p_.neighbour_band_m) continue;
        sup.push_back(c);
        double ang = std::atan2(c.dy, c.dx);
        if (ang < 0) ang += 2 * kPi;
        covered[std::min(7, static_cast<int>(ang / (kPi / 4)))] = true;
      }
    }
    const int missing = 8 - static_cast<int>(std::count(covered.begin(), covered.end(), true));
    if ((missing <= 1 && static_cast<int>(sup.size()) >= p_.min_support_voxels) ||
        r >= r_max - 1e-9)
      break;
    r = std::min(2.0 * r, r_max);
  }
  const int missing = 8 - static_cast<int>(std::count(covered.begin(), covered.end(), true));
  if (missing > 1 || static_cast<int>(sup.size()) < p_.min_support_voxels) return a;
  PlaneFitAccumulator acc;
  double sk = 0, skt = 0, W = 0;
  const double area_scale = res_ * res_ / 0.01;
  for (const Support& c : sup) {
    const double k = sparseKernel(c.d, r + 0.5 * res_) * c.w;
    acc.add(Eigen::Vector3d(c.dx, c.dy, c.z), k);
    sk += k;
    skt += k * c.t;
    W += k * area_scale;
  }
  PlaneFit fit;
  if (!(sk > 0) || !acc.solve(fit) || !fit.wellConditioned(0.04)) return a;
  const double t_mean = skt / sk;
  double spread = 0;
  for (const Support& c : sup) {
    const double k = sparseKernel(c.d, r + 0.5 * res_) * c.w;
    spread += k * (c.t - t_mean) * (c.t - t_mean);
  }
  spread /= sk;
  const Eigen::Vector3d& n = fit.normal;
  const double z_pred =
      fit.centroid.z() -
      (n.x() * (0.0 - fit.centroid.x()) + n.y() * (0.0 - fit.centroid.y())) / std::max(1e-6, n.z());
  bool blocked = false;
  for (const Obstacle& o : obstacles) {
    const double dz = o.z - z_pred;
    if (dz > p_.step_critical_m && dz <= clearance) blocked = true;
  }
  double t = blocked ? 1.0 : t_mean;
  if (fit.slope() >= p_.slope_critical_rad) t = 1.0;
  const double var = std::min(
      p_.prior_variance, 1.0 / (1.0 / p_.prior_variance + W / p_.measurement_variance) + spread);
  const int kz = key_of(z_pred);
  if (kz < 0 || kz > 65535) return a;
  a.found = true;
  a.key = octomap::OcTreeKey(ck[0], ck[1], static_cast<uint16_t>(kz));
  a.t = static_cast<float>(t);
  a.sigma2 = static_cast<float>(var);
  a.state = est.state(a.t, a.sigma2);
  a.flags = kFlagInferred;
  return a;
}

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expectSame(const VoxelAnswer& want, const VoxelAnswer& got, const char* what) {
  ASSERT_EQ(want.found, got.found) << what;
  if (!want.found) return;
  EXPECT_EQ(want.key, got.key) << what;
  EXPECT_TRUE(sameBits(want.t, got.t)) << what << ": t " << want.t << " vs " << got.t;
  EXPECT_TRUE(sameBits(want.sigma2, got.sigma2))
      << what << ": sigma2 " << want.sigma2 << " vs " << got.sigma2;
  EXPECT_EQ(want.state, got.state) << what;
  EXPECT_EQ(want.flags, got.flags) << what;
}

constexpr uint16_t kMid = 32768;

// A synthetic index around key (kMid, kMid): LiDAR-like rings of surface voxels on a tilted
// floor, a raised deck patch, scattered obstacles over the floor and random gaps, with random
// endpoint counts, scores and flags: sparse and dense places, one-sided edges, all sectors.
VoxelIndex syntheticIndex(std::mt19937& rng, double res) {
  VoxelIndex index;
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const auto put = [&](int kx, int ky, double z, bool surface) {
    IndexedVoxel v;
    v.kx = static_cast<uint16_t>(kx);
    v.ky = static_cast<uint16_t>(ky);
    v.kz = static_cast<uint16_t>(std::floor(z / res) + kMid);
    v.z = static_cast<float>(z);
    v.n = static_cast<uint16_t>(u01(rng) < 0.1 ? 0 : 1 + static_cast<int>(u01(rng) * 4));
    v.flags =
        static_cast<uint8_t>((surface ? kFlagSurface : 0) | (u01(rng) < 0.05 ? kFlagFilled : 0));
    v.t_q = u01(rng) < 0.05 ? TravOcTreeNode::kNoScore
                            : static_cast<uint16_t>(u01(rng) * u01(rng) * 65534);
    v.sigma2 = 0.01f;
    index.upsert(v);
  };
  const int half = static_cast<int>(6.0 / res);
  const double cx = (u01(rng) - 0.5) * 2.0, cy = (u01(rng) - 0.5) * 2.0;
  const double ring_gap = 0.4 + u01(rng);
  for (int dy = -half; dy <= half; ++dy) {
    for (int dx = -half; dx <= half; ++dx) {
      const double x = dx * res, y = dy * res;
      const double rr = std::hypot(x - cx, y - cy);
      const double z = 0.012 + 0.05 * x - 0.03 * y + 0.01 * std::sin(3 * x);
      const bool on_ring = std::fmod(rr, ring_gap) < res;
      const bool dense = x > 2.0 && y > -1.0;           // a fully seen patch with a one-sided edge
      const bool deck = x < -3.0 && std::abs(y) < 1.5;  // a raised slab
      if (deck) {
        if (u01(rng) < 0.7) put(kMid + dx, kMid + dy, 0.45, true);
        continue;
      }
      if ((on_ring || dense) && u01(rng) < 0.9) put(kMid + dx, kMid + dy, z, true);
      if (u01(rng) < 0.003) {  // a post: occupied voxels above the floor
        for (double h = 0.25; h < 0.8; h += res) put(kMid + dx, kMid + dy, z + h, h + res >= 0.8);
      }
    }
  }
  return index;
}

void compareOnRandomColumns(double res, unsigned seed, int columns) {
  RobotParams params = test::testParams();
  params.resolution_m = res;
  const TraversabilityEstimator est(params, res);
  std::mt19937 rng(seed);
  const VoxelIndex index = syntheticIndex(rng, res);
  ColumnInference cached(est, index, res, true);
  ColumnInference uncached(est, index, res, false);
  std::uniform_int_distribution<int> off(-static_cast<int>(6.5 / res), static_cast<int>(6.5 / res));
  std::uniform_real_distribution<double> zs(-0.6, 1.0);
  int found = 0;
  for (int i = 0; i < columns; ++i) {
    const octomap::OcTreeKey ck(static_cast<uint16_t>(kMid + off(rng)),
                                static_cast<uint16_t>(kMid + off(rng)), 0);
    const double z = i % 3 == 0 ? zs(rng) : 0.0;
    const VoxelAnswer want = referenceInfer(est, index, res, ck, z, res);
    found += want.found;
    expectSame(want, cached.infer(ck, z, res), "cached");
    expectSame(want, uncached.infer(ck, z, res), "uncached");
    expectSame(want, est.infer(index, ck, z, res), "estimator");
    if (testing::Test::HasFailure()) return;
  }
  // The data must exercise both outcomes.
  EXPECT_GT(found, columns / 10);
  EXPECT_LT(found, columns * 9 / 10);
}

TEST(ColumnInference, EqualsTheGrowingDiscRuleAt10cm) { compareOnRandomColumns(0.1, 1, 1500); }
TEST(ColumnInference, EqualsTheGrowingDiscRuleAt5cm) { compareOnRandomColumns(0.05, 2, 1500); }
TEST(ColumnInference, EqualsTheGrowingDiscRuleAt2cm) { compareOnRandomColumns(0.02, 3, 300); }

// Queries swept row by row over a square twice the map's (so that several in a row share a cell,
// as a sorted batch's do), with the map in the middle: whole cells off the map are answered by
// the test for the cell, the cells at its edge by the test per column, both as the rule does.
TEST(ColumnInference, EqualsTheGrowingDiscRuleOffTheMapAndAtItsEdge) {
  for (const double res : {0.1, 0.05}) {
    RobotParams params = test::testParams();
    params.resolution_m = res;
    const TraversabilityEstimator est(params, res);
    std::mt19937 rng(4);
    const VoxelIndex index = syntheticIndex(rng, res);
    ColumnInference cached(est, index, res, true);
    const int half = static_cast<int>(12.0 / res), step = static_cast<int>(0.3 / res);
    int found = 0, queries = 0;
    for (int dy = -half; dy <= half; dy += 7 * step) {
      for (int dx = -half; dx <= half; dx += step) {
        const octomap::OcTreeKey ck(static_cast<uint16_t>(kMid + dx),
                                    static_cast<uint16_t>(kMid + dy), 0);
        const VoxelAnswer want = referenceInfer(est, index, res, ck, 0.0, res);
        found += want.found;
        ++queries;
        expectSame(want, cached.infer(ck, 0.0, res), "cached");
        if (testing::Test::HasFailure()) return;
      }
    }
    EXPECT_GT(found, queries / 20) << res;
    EXPECT_LT(found, queries / 2) << res;
  }
}

}  // namespace
}  // namespace octotrav
