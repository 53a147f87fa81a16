// A map replaying another's estimates (EstimateLog) ends equal to one that computed its own,
// takes every batch when it applies the same changes, and computes itself when it does not.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "MapTestUtils.h"
#include "octree_trav/EstimateLog.h"

namespace octotrav {
namespace {

using test::sampleSurface;
using test::testParams;

// A patch of floor with a 0.15 m step, seen from (x, 0, 1) (world frame), a little noisy.
octomap::Pointcloud patch(double x, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.005);
  octomap::Pointcloud pc;
  for (const auto& p : sampleSurface(x - 1.5, x + 1.5, -1.5, 1.5, 0.03,
                                     [](double px, double) { return px > 0.4 ? 0.15 : 0.0; })) {
    pc.push_back(p.x(), p.y(), static_cast<float>(p.z() + noise(rng)));
  }
  return pc;
}

void expectSameScores(const TraversabilityMap& a, const TraversabilityMap& b) {
  ASSERT_EQ(a.index().size(), b.index().size());
  std::size_t scored = 0;
  a.index().forEach([&](const IndexedVoxel& va) {
    const IndexedVoxel* vb = b.index().find(va.key());
    ASSERT_NE(vb, nullptr);
    EXPECT_EQ(va.t_q, vb->t_q);
    EXPECT_TRUE((std::isnan(va.sigma2) && std::isnan(vb->sigma2)) || va.sigma2 == vb->sigma2);
    scored += va.t_q != TravOcTreeNode::kNoScore;
  });
  EXPECT_GT(scored, 100u);
}

TEST(EstimateLog, ACopyApplyingTheSameScansTakesEveryBatchAndEndsEqual) {
  TraversabilityMap first(testParams()), second(testParams()), alone(testParams());
  EstimateLog log;
  std::size_t batches = 0;
  for (int i = 0; i < 6; ++i) {
    const octomap::Pointcloud pc = patch(0.3 * i, static_cast<unsigned>(i));
    const octomap::point3d origin(static_cast<float>(0.3 * i), 0.f, 1.f);
    log.clear();
    first.recordEstimatesTo(&log);
    ASSERT_TRUE(first.insertScanWorld(pc, origin));
    first.recordEstimatesTo(nullptr);
    batches += log.batches();
    second.replayEstimatesFrom(&log);
    ASSERT_TRUE(second.insertScanWorld(pc, origin));
    second.replayEstimatesFrom(nullptr);
    ASSERT_TRUE(alone.insertScanWorld(pc, origin));
  }
  EXPECT_EQ(batches, 6u);
  EXPECT_EQ(log.replayed(), 6u);
  EXPECT_EQ(log.mismatches(), 0u);
  expectSameScores(second, alone);
  expectSameScores(first, alone);
}

TEST(EstimateLog, ACopyApplyingAnotherScanComputesItsOwn) {
  TraversabilityMap first(testParams()), second(testParams()), alone(testParams());
  EstimateLog log;
  first.recordEstimatesTo(&log);
  ASSERT_TRUE(first.insertScanWorld(patch(0.0, 1), octomap::point3d(0.f, 0.f, 1.f)));
  // Not the scan the log was made with: its voxels differ, so nothing is taken from it.
  second.replayEstimatesFrom(&log);
  ASSERT_TRUE(second.insertScanWorld(patch(0.7, 2), octomap::point3d(0.7f, 0.f, 1.f)));
  second.replayEstimatesFrom(nullptr);
  ASSERT_TRUE(alone.insertScanWorld(patch(0.7, 2), octomap::point3d(0.7f, 0.f, 1.f)));
  EXPECT_EQ(log.replayed(), 0u);
  EXPECT_EQ(log.mismatches(), 1u);
  expectSameScores(second, alone);
}

}  // namespace
}  // namespace octotrav
