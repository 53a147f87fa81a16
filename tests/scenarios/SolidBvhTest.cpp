#include <gtest/gtest.h>

#include <random>

#include "scenarios/ConvexSolid.h"
#include "scenarios/CylinderSolid.h"
#include "scenarios/SolidBvh.h"

using namespace octotrav::scenarios;
using Eigen::Vector3d;

namespace {
std::vector<std::unique_ptr<Solid>> randomSolids(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::unique_ptr<Solid>> s;
  for (int i = 0; i < n; ++i) {
    const Vector3d c(u(rng) * 20 - 10, u(rng) * 20 - 10, u(rng));
    if (i % 5 == 0) {
      s.push_back(
          std::make_unique<CylinderSolid>(c.x(), c.y(), 0.1 + 0.3 * u(rng), 0, c.z() + 0.2));
    } else {
      s.push_back(std::make_unique<ConvexSolid>(
          ConvexSolid::box(c, Vector3d(0.1 + u(rng), 0.1 + u(rng), 0.1 + u(rng)), u(rng) * 3)));
    }
  }
  return s;
}
}  // namespace

TEST(SolidBvhTest, CastRayAgreesWithEverySolidTriedInTurn) {
  std::mt19937 rng(5);
  auto solids = randomSolids(rng, 300);
  // The same solids again for the brute force: the BVH takes ownership of the first set.
  std::mt19937 rng_copy(5);
  const std::vector<std::unique_ptr<Solid>> copy = randomSolids(rng_copy, 300);
  SolidBvh bvh(std::move(solids));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vector3d o(u(rng) * 12, u(rng) * 12, 0.5 + u(rng) * 0.5);
    const Vector3d d = Vector3d(u(rng), u(rng), 0.3 * u(rng)).normalized();
    double best = 30.0;
    bool brute = false;
    for (const auto& s : copy) {
      double t;
      if (s->intersectRay(o, d, best, t) && t < best) {
        best = t;
        brute = true;
      }
    }
    double t_bvh = -1;
    const bool hit = bvh.castRay(o, d, 30.0, t_bvh);
    ASSERT_EQ(hit, brute) << "ray " << i;
    if (hit) {
      EXPECT_NEAR(t_bvh, best, 1e-9) << "ray " << i;
      ++hits;
    }
  }
  EXPECT_GT(hits, 200) << "the test should exercise hits";
}

TEST(SolidBvhTest, ColumnIntervalsAreMergedAndSorted) {
  std::vector<std::unique_ptr<Solid>> s;
  s.push_back(std::make_unique<ConvexSolid>(
      ConvexSolid::box(Vector3d(0, 0, -0.1), Vector3d(4, 4, 0.2), 0)));  // floor [-0.2, 0]
  s.push_back(std::make_unique<ConvexSolid>(
      ConvexSolid::box(Vector3d(0, 0, 0.025), Vector3d(1, 1, 0.05), 0)));  // on it: [0, 0.05]
  s.push_back(std::make_unique<ConvexSolid>(
      ConvexSolid::box(Vector3d(0, 0, 2.9), Vector3d(1, 1, 0.2), 0)));  // deck [2.8, 3.0]
  SolidBvh bvh(std::move(s));
  const auto iv = bvh.columnIntervals(0.1, 0.1);
  ASSERT_EQ(iv.size(), 2u);
  EXPECT_NEAR(iv[0].x(), -0.2, 1e-12);
  EXPECT_NEAR(iv[0].y(), 0.05, 1e-12);
  EXPECT_NEAR(iv[1].x(), 2.8, 1e-12);
  EXPECT_NEAR(iv[1].y(), 3.0, 1e-12);
  EXPECT_EQ(bvh.columnIntervals(1.5, 1.5).size(), 1u);
  EXPECT_TRUE(bvh.columnIntervals(5, 5).empty());
}
