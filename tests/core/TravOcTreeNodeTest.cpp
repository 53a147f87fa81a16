#include "octree_trav/TravOcTreeNode.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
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

// A node's local-support bit and an answer's inferred bit once shared 0x08: a reader of a
// node's flags with the answers' names (or the reverse) took one for the other. Each flag now
// has a bit of its own; the node's five keep their places in .ot files.
TEST(TravOcTreeNode, EveryFlagHasABitOfItsOwnAndOnlyTheNodesOnesAreStored) {
  const uint8_t all[] = {kFlagTouched,      kFlagSurface,       kFlagFilled,
                         kFlagLocalSupport, kFlagSeenFromBelow, kFlagInferred};
  uint8_t seen = 0;
  for (const uint8_t f : all) {
    EXPECT_EQ(f & (f - 1), 0) << "flag " << int(f) << " is one bit";
    EXPECT_EQ(seen & f, 0) << "flag " << int(f) << " shares a bit";
    seen = static_cast<uint8_t>(seen | f);
  }
  EXPECT_EQ(kFlagInferred & TravOcTreeNode::kStoredFlags, 0);
  EXPECT_EQ(kFlagLocalSupport & kAnswerFlags, 0);
  // A node cannot hold the answers' bit: given every bit, it keeps its five.
  TravOcTreeNode n;
  n.setFlags(0xFF);
  EXPECT_EQ(n.flags(), TravOcTreeNode::kStoredFlags);
  EXPECT_FALSE(n.flags() & kFlagInferred);
  // The file's flags byte (after value, z, n, z_run, t, sigma2) is as it was: 0x08 is local
  // support, 0x02 surface.
  TravOcTreeNode m;
  m.setFlags(kFlagSurface | kFlagLocalSupport);
  char buf[TravOcTreeNode::kSerializedBytes];
  m.writeTo(buf);
  EXPECT_EQ(static_cast<uint8_t>(buf[4 + 4 + 2 + 2 + 2 + 4]), 0x0A);
  TravOcTreeNode r;
  uint32_t last_touch = 0;
  r.readFrom(buf, last_touch);
  EXPECT_EQ(r.flags(), kFlagSurface | kFlagLocalSupport);
}

TEST(TravOcTreeNode, IsSmallAndSerialisesEveryField) {
  EXPECT_EQ(sizeof(TravOcTreeNode), 24u);
  TravOcTreeNode a;
  a.setLogOdds(1.25f);
  a.addHeightSample(0.51f);
  a.addHeightSample(0.53f);
  a.setScore(0.3f);
  a.setSigma2(0.0125f);
  a.setFlags(kFlagSurface);
  a.addTouch();
  char buf[TravOcTreeNode::kSerializedBytes];
  EXPECT_EQ(a.writeTo(buf, 1700000000u), buf + sizeof(buf));
  TravOcTreeNode b;
  uint32_t last_touch = 0;
  EXPECT_EQ(b.readFrom(buf, last_touch), buf + sizeof(buf));
  EXPECT_TRUE(a == b);
  EXPECT_EQ(last_touch, 1700000000u);
  EXPECT_FLOAT_EQ(b.zMean(), 0.52f);
  EXPECT_EQ(b.pointCount(), 2);
  EXPECT_FLOAT_EQ(b.zRunningMean(), 0.52f);
  EXPECT_NEAR(b.score(), 0.3f, 1e-4);
  EXPECT_NEAR(b.sigma2(), 0.0125f, 0.0125f / 4096);
  EXPECT_EQ(b.flags(), kFlagSurface | kFlagTouched);
  EXPECT_EQ(b.touchCount(), 1);
  EXPECT_TRUE(b.isTouched());
  // The stream form writes the same bytes with a last touch of 0.
  std::stringstream s;
  a.writeData(s);
  EXPECT_EQ(s.str().size(), TravOcTreeNode::kSerializedBytes);
  TravOcTreeNode c;
  c.readData(s);
  EXPECT_TRUE(a == c);
}

TEST(TravOcTreeNode, Sigma2IsKeptToARelativeQuantum) {
  for (float v : {1e-7f, 3.3e-5f, 0.00123f, 0.0199f, 0.02f, 0.0201f, 0.1f, 0.25f, 1.f, 17.f}) {
    TravOcTreeNode n;
    n.setSigma2(v);
    EXPECT_NEAR(n.sigma2(), v, v / 4096) << v;
    // Stored values survive another quantisation (the file holds them as floats).
    EXPECT_EQ(TravOcTreeNode::quantiseSigma2(n.sigma2()), n.sigma2Quantized()) << v;
  }
  TravOcTreeNode n;
  n.setSigma2(0.f);
  EXPECT_EQ(n.sigma2(), 0.f);
  n.setSigma2(1e-9f);
  EXPECT_EQ(n.sigma2(), 0.f);
  n.setSigma2(1e6f);
  EXPECT_GT(n.sigma2(), 255.f);
  n.setSigma2(std::numeric_limits<float>::infinity());
  EXPECT_GT(n.sigma2(), 255.f);
  n.setSigma2(std::nanf(""));
  EXPECT_TRUE(std::isnan(n.sigma2()));
  // Monotonic: the order of values, and so a comparison with a threshold, is kept up to ties.
  uint16_t prev = 0;
  for (float v = 1e-6f; v < 200.f; v *= 1.0007f) {
    const uint16_t q = TravOcTreeNode::quantiseSigma2(v);
    EXPECT_GE(q, prev);
    prev = q;
  }
}

TEST(TravOcTreeNode, SeenFromBelowOnlyUntilAHitFromAboveOrATouch) {
  TravOcTreeNode n;
  n.addHeightSample(2.7f, /*from_below=*/true);
  EXPECT_TRUE(n.isSeenFromBelow());
  n.addHeightSample(2.71f, true);
  EXPECT_TRUE(n.isSeenFromBelow());
  EXPECT_EQ(n.pointCount(), 2);
  n.addHeightSample(2.74f, false);  // seen from above: a top face after all, at its own height
  EXPECT_FALSE(n.isSeenFromBelow());
  EXPECT_EQ(n.pointCount(), 1);
  EXPECT_NEAR(n.zMean(), 2.74f, 1e-4);
  n.addHeightSample(2.7f, true);  // and stays one; the underside's endpoint is not its height
  EXPECT_FALSE(n.isSeenFromBelow());
  EXPECT_EQ(n.pointCount(), 1);
  EXPECT_NEAR(n.zMean(), 2.74f, 1e-4);
  // A voxel first seen from above is never marked.
  TravOcTreeNode top;
  top.addHeightSample(3.0f, false);
  top.addHeightSample(3.0f, true);
  EXPECT_FALSE(top.isSeenFromBelow());
  // A touch is a contact from above; cleared statistics forget the direction.
  TravOcTreeNode touched;
  touched.addHeightSample(1.0f, true);
  touched.addTouch();
  EXPECT_FALSE(touched.isSeenFromBelow());
  TravOcTreeNode cleared;
  cleared.addHeightSample(1.0f, true);
  cleared.clearHeightStats();
  EXPECT_FALSE(cleared.isSeenFromBelow());
  EXPECT_FALSE(cleared.hasPayload());
}

TEST(TravOcTreeNode, HeightsAreKeptToATenthOfAMillimetre) {
  for (float z : {-3.14159f, -0.00004f, 0.f, 0.05f, 1.23456f, 42.4242f, 6000.1f}) {
    TravOcTreeNode n;
    n.setHeightStats(z, 1);
    EXPECT_NEAR(n.zMean(), z, 0.5e-4 + 1e-6 * std::abs(z)) << z;
    EXPECT_EQ(n.zMean(), n.zRunningMean());
  }
  TravOcTreeNode far;
  far.setHeightStats(1e6f, 1);
  EXPECT_NEAR(far.zMean(), TravOcTreeNode::kZLimit, 1e-2);
  far.setHeightStats(-1e6f, 1);
  EXPECT_NEAR(far.zMean(), -TravOcTreeNode::kZLimit, 1e-2);
  // Flags share the word with the height and do not disturb it.
  TravOcTreeNode n;
  n.setHeightStats(-1.5f, 2);
  n.setFlags(kFlagSurface | kFlagFilled | kFlagLocalSupport | kFlagSeenFromBelow);
  EXPECT_FLOAT_EQ(n.zMean(), -1.5f);
  EXPECT_EQ(n.flags(), kFlagSurface | kFlagFilled | kFlagLocalSupport | kFlagSeenFromBelow);
  n.setHeightStats(2.5f, 2);
  EXPECT_EQ(n.flags(), kFlagSurface | kFlagFilled | kFlagLocalSupport | kFlagSeenFromBelow);
}

TEST(TravOcTreeNodeHeight, RunningMeanOfManySamplesStaysNearTheTrueMean) {
  TravOcTreeNode n;
  double sum = 0;
  for (int i = 0; i < 2000; ++i) {
    const float z = 0.73f + 0.01f * static_cast<float>((i * 7919) % 11 - 5) / 5.f;
    sum += z;
    n.addHeightSample(z);
    EXPECT_LE(std::abs(n.zMean() - n.zRunningMean()), TravOcTreeNode::kZCommitTolerance + 1e-4f);
  }
  EXPECT_NEAR(n.zRunningMean(), sum / 2000, 2e-3);
}

TEST(TravOcTreeNode, ReadingAnOffsetTooLargeForTheNodeCommitsIt) {
  TravOcTreeNode a;
  a.setHeightStats(1.f, 5);
  char buf[TravOcTreeNode::kSerializedBytes];
  a.writeTo(buf);
  const int16_t big = 500;  // 5 cm: more than a node holds
  std::memcpy(buf + 4 + 4 + 2, &big, sizeof(big));
  TravOcTreeNode b;
  uint32_t last_touch = 0;
  b.readFrom(buf, last_touch);
  EXPECT_NEAR(b.zMean(), 1.05f, 1e-4);
  EXPECT_EQ(b.zMean(), b.zRunningMean());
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

// Every reader of a score code goes through dequantiseScore: in double for the kernel's sums,
// cast to float for answers. Its float must be what the float division the readers used before
// gave, for every code, or answers and pictures would move by an ulp.
TEST(TravOcTreeNode, EveryScoreCodeReadsBackAsItsFloatQuotientAndRequantisesToItself) {
  for (uint32_t q = 0; q < TravOcTreeNode::kNoScore; ++q) {
    const uint16_t code = static_cast<uint16_t>(q);
    const double t = TravOcTreeNode::dequantiseScore(code);
    ASSERT_EQ(t, static_cast<double>(q) / 65534.0) << "code " << q;
    ASSERT_EQ(static_cast<float>(t), static_cast<float>(q) / 65534.f) << "code " << q;
    ASSERT_EQ(TravOcTreeNode::quantiseScore(static_cast<float>(t)), code) << "code " << q;
  }
  EXPECT_TRUE(std::isnan(TravOcTreeNode::dequantiseScore(TravOcTreeNode::kNoScore)));
  EXPECT_EQ(TravOcTreeNode::dequantiseScore(0), 0.0);
  EXPECT_EQ(TravOcTreeNode::dequantiseScore(65534), 1.0);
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
  for (int i = 0; i < 300; ++i) n.addTouch();
  EXPECT_EQ(n.touchCount(), 255);
  EXPECT_TRUE(n.isTouched());
}

}  // namespace
}  // namespace octotrav
