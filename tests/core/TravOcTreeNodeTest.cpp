#include "octree_trav/TravOcTreeNode.h"

#include <gtest/gtest.h>

#include <cmath>

#include <sstream>

namespace octotrav {
namespace {

TEST(TravOcTreeNodeHeight, FollowsTheMeanEarlyThenOnlyBeyondTheTolerance) {
  TravOcTreeNode a;
  for (float z : {0.50f, 0.52f, 0.54f}) a.addHeightSample(z);
  EXPECT_FLOAT_EQ(a.zMean(), 0.52f);  // the first samples are followed exactly
  // A sample that moves the mean by 2.5 mm: the running mean moves, the used height stays.
  a.addHeightSample(0.53f);
  EXPECT_NEAR(a.zRunningMean(), 0.5225f, 1e-4);
  EXPECT_FLOAT_EQ(a.zMean(), 0.52f);
  // Samples that carry the mean 4 mm or more away: the used height follows, and never lags
  // the running mean by more than the tolerance.
  for (int i = 0; i < 4; ++i) {
    a.addHeightSample(0.55f);
    EXPECT_LE(std::abs(a.zMean() - a.zRunningMean()), TravOcTreeNode::kZCommitTolerance + 1e-4f);
  }
  EXPECT_NEAR(a.zRunningMean(), (0.50f + 0.52f + 0.54f + 0.53f + 4 * 0.55f) / 8, 1e-4);
  EXPECT_GT(a.zMean(), 0.53f);
}

TEST(TravOcTreeNode, IsSmallAndSerialisesEveryField) {
  EXPECT_LE(sizeof(TravOcTreeNode), 32u);
  TravOcTreeNode a;
  a.setLogOdds(1.25f);
  a.addHeightSample(0.51f);
  a.addHeightSample(0.53f);
  a.setScore(0.3f);
  a.setSigma2(0.0125f);
  a.setFlags(kFlagSurface);
  a.addTouch(1700000000.7);
  std::stringstream s;
  a.writeData(s);
  EXPECT_EQ(s.str().size(), TravOcTreeNode::kSerializedBytes);
  TravOcTreeNode b;
  b.readData(s);
  EXPECT_TRUE(a == b);
  EXPECT_FLOAT_EQ(b.zMean(), 0.52f);
  EXPECT_EQ(b.pointCount(), 2);
  EXPECT_FLOAT_EQ(b.zRunningMean(), 0.52f);
  EXPECT_NEAR(b.score(), 0.3f, 1e-4);
  EXPECT_EQ(b.touchCount(), 1);
  EXPECT_TRUE(b.isTouched());
  EXPECT_EQ(b.lastTouchSeconds(), 1700000000u);
}

TEST(TravOcTreeNode, ScoreIsQuantisedAndNaNMeansNone) {
  TravOcTreeNode n;
  EXPECT_TRUE(std::isnan(n.score()));
  EXPECT_TRUE(std::isnan(n.sigma2()));
  n.setScore(1.5f);
  EXPECT_FLOAT_EQ(n.score(), 1.f);
  n.setScore(0.123456f);
  EXPECT_NEAR(n.score(), 0.123456f, 1.0 / 65534);
  n.setScore(std::nanf(""));
  EXPECT_TRUE(std::isnan(n.score()));
  EXPECT_FALSE(n.hasPayload());
}

TEST(TravOcTreeNode, EqualityComparesPayloadNotJustOccupancy) {
  TravOcTreeNode a, b;
  a.setLogOdds(0.85f);
  b.setLogOdds(0.85f);
  EXPECT_TRUE(a == b);
  b.setScore(0.2f);
  EXPECT_FALSE(a == b);
}

TEST(TravOcTreeNode, TouchCountSaturates) {
  TravOcTreeNode n;
  for (int i = 0; i < 300; ++i) n.addTouch(i);
  EXPECT_EQ(n.touchCount(), 255);
  EXPECT_EQ(n.lastTouchSeconds(), 299u);
}

}  // namespace
}  // namespace octotrav
