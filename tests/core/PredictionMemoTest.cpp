#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "MapTestUtils.h"
#include "octree_trav/ColumnInference.h"
#include "octree_trav/TraversabilityMap.h"

namespace octotrav {
namespace {

template <typename T>
bool sameBits(T a, T b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

/// Two maps of the same rings and deck (test::ringsAndDeck, at 0.1 m), one with the memo and
/// one without: every change is made to both, and their answers must stay the same bits.
struct Twins {
  static constexpr double kRes = 0.1;
  TraversabilityMap with{test::testParams(kRes)}, without{test::testParams(kRes)};
  Twins() {
    without.setPredictionMemo(false);
    test::addEndpoints(with, test::ringsAndDeck(kRes));
    test::addEndpoints(without, test::ringsAndDeck(kRes));
  }
};

std::vector<std::array<double, 3>> queryPoints(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> xy(-7.0, 7.0);
  std::vector<std::array<double, 3>> pts;
  for (int i = 0; i < 3000; ++i) pts.push_back({xy(rng), xy(rng), i % 5 == 0 ? 1.2 : 0.0});
  return pts;
}

/// The answers of the map with the memo against those of its twin without: the same bits.
/// Returns how many were predicted.
int expectSameAnswers(const TraversabilityMap& with, const TraversabilityMap& without,
                      const std::vector<std::array<double, 3>>& pts, const char* when) {
  const std::vector<VoxelAnswer> a = with.queryPoints(pts), b = without.queryPoints(pts);
  EXPECT_EQ(a.size(), b.size());
  int predicted = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    const VoxelAnswer &x = a[i], &y = b[i];
    const bool same = x.found == y.found && x.key == y.key && sameBits(x.x, y.x) &&
                      sameBits(x.y, y.y) && sameBits(x.z, y.z) && sameBits(x.t, y.t) &&
                      sameBits(x.sigma2, y.sigma2) && x.state == y.state && x.flags == y.flags;
    EXPECT_TRUE(same) << when << ": point " << i << " (" << pts[i][0] << ", " << pts[i][1] << ", "
                      << pts[i][2] << "): t " << x.t << " vs " << y.t;
    if (!same) return predicted;
    predicted += (y.flags & kFlagInferred) != 0;
  }
  return predicted;
}

TEST(PredictionMemo, RepeatedQueriesAreAnsweredFromItWithTheSameAnswers) {
  Twins twins;
  TraversabilityMap &with = twins.with, &without = twins.without;
  const auto pts = queryPoints(1);
  const int predicted = expectSameAnswers(with, without, pts, "first");
  ASSERT_GT(predicted, 100);
  const PredictionMemo::Stats first = with.predictionMemoStats();
  EXPECT_EQ(first.hits, 0u);
  EXPECT_GT(first.entries, static_cast<std::size_t>(predicted));  // "nothing" is kept as well
  expectSameAnswers(with, without, pts, "again");
  const PredictionMemo::Stats again = with.predictionMemoStats();
  EXPECT_EQ(again.misses, first.misses);
  EXPECT_EQ(again.hits, first.misses);
  // One point at a time goes through it too.
  for (std::size_t i = 0; i < 200; ++i) {
    const VoxelAnswer a = with.query(pts[i][0], pts[i][1], pts[i][2]);
    const VoxelAnswer b = without.query(pts[i][0], pts[i][1], pts[i][2]);
    ASSERT_EQ(a.found, b.found) << i;
    EXPECT_TRUE(sameBits(a.t, b.t)) << i;
    EXPECT_EQ(a.key, b.key) << i;
  }
  EXPECT_GT(with.predictionMemoStats().hits, again.hits);
  EXPECT_EQ(without.predictionMemoStats().entries, 0u);
  EXPECT_EQ(without.predictionMemoStats().hits, 0u);
}

// Every kind of change, each followed by the same queries on both twins: a prediction the memo
// kept past a change that reaches it would differ from the twin's.
TEST(PredictionMemo, EveryChangeForgetsWhatItCanReachAndNothingElse) {
  Twins twins;
  TraversabilityMap &with = twins.with, &without = twins.without;
  const double res = Twins::kRes;
  const auto pts = queryPoints(2);
  expectSameAnswers(with, without, pts, "filled");
  const std::vector<VoxelAnswer> before = with.queryPoints(pts);
  const auto changedAnswers = [&] {
    const std::vector<VoxelAnswer> now = with.queryPoints(pts);
    int n = 0;
    for (std::size_t i = 0; i < now.size(); ++i) {
      n += now[i].found != before[i].found || !sameBits(now[i].t, before[i].t);
    }
    return n;
  };

  // A patch of floor between two rings: its scores and the predictions around it change.
  const auto patch = test::sampleSurface(2.9, 3.4, 2.9, 3.4, res / 2,
                                         [](double x, double) { return 0.012 + 0.05 * x; });
  PredictionMemo::Stats s0 = with.predictionMemoStats();
  test::addEndpoints(with, patch);
  test::addEndpoints(without, patch);
  EXPECT_GT(with.predictionMemoStats().forgotten, s0.forgotten);
  s0 = with.predictionMemoStats();
  expectSameAnswers(with, without, pts, "after a patch");
  EXPECT_GT(changedAnswers(), 0);
  // Far from the patch, the memo still answered.
  EXPECT_GT(with.predictionMemoStats().hits, s0.hits);

  // A scan inserted with the update deferred: new voxels and heights now, scores later. Its
  // circle crosses four rings: their voxels get other heights, or a voxel on top (no longer
  // surface voxels), which the predictions around them read before any score changes.
  with.setRefreshEvery(0);
  without.setRefreshEvery(0);
  octomap::Pointcloud scan;
  int k = 0;
  for (double a = 0; a < 2 * M_PI; a += 0.003) {
    scan.push_back(static_cast<float>(2.5 + 1.6 * std::cos(a)),
                   static_cast<float>(-2.5 + 1.6 * std::sin(a)), ++k % 2 ? 0.09f : 0.15f);
  }
  const octomap::point3d origin(2.5f, -2.5f, 1.0f);
  const std::vector<VoxelAnswer> before_scan = with.queryPoints(pts);
  ASSERT_TRUE(with.insertScanWorld(scan, origin).isOk());
  ASSERT_TRUE(without.insertScanWorld(scan, origin).isOk());
  expectSameAnswers(with, without, pts, "after a scan, update pending");
  const std::vector<VoxelAnswer> after_scan = with.queryPoints(pts);
  int moved = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    moved += after_scan[i].found != before_scan[i].found ||
             !sameBits(after_scan[i].t, before_scan[i].t) ||
             after_scan[i].key != before_scan[i].key;
  }
  EXPECT_GT(moved, 0) << "the pending scan changed no answer: it tests nothing";
  with.refreshTraversability();
  without.refreshTraversability();
  expectSameAnswers(with, without, pts, "after the update");

  // Touches: a touched voxel's score, and a filled voxel where the LiDAR saw nothing.
  const std::vector<TouchObservation> touches = {{0.8, 0.0, 0.012, 1.0}, {-2.35, 2.35, 0.01, 1.0}};
  ASSERT_TRUE(with.applyTouches(touches).isOk());
  ASSERT_TRUE(without.applyTouches(touches).isOk());
  expectSameAnswers(with, without, pts, "after touches");

  // Everything recomputed, then everything cleared.
  with.recomputeAll();
  without.recomputeAll();
  EXPECT_EQ(with.predictionMemoStats().entries, 0u);
  expectSameAnswers(with, without, pts, "after recomputeAll");
  with.clear();
  without.clear();
  EXPECT_EQ(with.predictionMemoStats().entries, 0u);
  expectSameAnswers(with, without, pts, "after clear");
}

TEST(PredictionMemo, ForgetsOnlyTheBlocksWithinReachOfAChange) {
  // 3.2 m at 0.1 m: two blocks of 16 columns on each side; a clearance of 0.5 m.
  PredictionMemo memo(32.0, 0.1, 0.5);
  const PredictionMemo::Prediction p{true, 32768, 0.25f, 0.01f};
  const uint16_t c = 32768;
  // One prediction per block along a row, from the changed column's block out to 4 blocks.
  for (int b = 0; b <= 4; ++b) memo.insert({static_cast<uint16_t>(c + 16 * b), c, 0.0}, p);
  memo.insert({c, c, 1.5}, p);  // another height in the same column
  ASSERT_EQ(memo.stats().entries, 6u);
  memo.forgetAround(std::vector<octomap::OcTreeKey>{octomap::OcTreeKey(c, c, 32768)});
  // The changed block and the two next to it go; 3 and 4 blocks away stay.
  EXPECT_EQ(memo.stats().entries, 2u);
  EXPECT_EQ(memo.stats().forgotten, 4u);
  PredictionMemo::Prediction out;
  EXPECT_FALSE(memo.find({c, c, 0.0}, out));
  EXPECT_FALSE(memo.find({static_cast<uint16_t>(c + 32), c, 0.0}, out));
  EXPECT_TRUE(memo.find({static_cast<uint16_t>(c + 48), c, 0.0}, out));
  EXPECT_TRUE(memo.find({static_cast<uint16_t>(c + 64), c, 0.0}, out));
  EXPECT_EQ(out.kz, 32768);
  EXPECT_FLOAT_EQ(out.t, 0.25f);
  // A height is kept by its bits: another height of the same column is another prediction.
  EXPECT_FALSE(memo.find({static_cast<uint16_t>(c + 64), c, 1e-9}, out));
  memo.clear();
  EXPECT_EQ(memo.stats().entries, 0u);
}

TEST(PredictionMemo, ForgetsByDiscAndByTheLevelsAPredictionReads) {
  PredictionMemo memo(32.0, 0.1, 0.5);
  const PredictionMemo::Prediction p{true, 32768, 0.25f, 0.01f};
  const uint16_t c = 32768;
  // A prediction at z = 0 reads the levels from key(-0.5) - 1 to key(1.0) + 1.
  const std::pair<int, int> levels = ColumnInference::readLevels(0.0, 0.1, 0.5);
  ASSERT_EQ(levels.first, 32768 - 6);
  ASSERT_EQ(levels.second, 32768 + 11);
  const auto fill = [&] {
    memo.clear();
    memo.insert({c, c, 0.0}, p);
    // Two blocks away on both axes: its nearest column is 32 * sqrt(2) columns from (c, c).
    memo.insert({static_cast<uint16_t>(c + 32), static_cast<uint16_t>(c + 32), 0.0}, p);
    // Two blocks away on one axis: 32 columns, at the edge of the disc.
    memo.insert({static_cast<uint16_t>(c + 32), c, 0.0}, p);
  };
  const auto kept = [&](uint16_t x, uint16_t y) {
    PredictionMemo::Prediction out;
    return memo.find({x, y, 0.0}, out);
  };
  const auto change = [&](int kz) {
    memo.forgetAround(
        std::vector<octomap::OcTreeKey>{octomap::OcTreeKey(c, c, static_cast<uint16_t>(kz))});
  };
  // Within the levels: the disc reaches the block on the axis, not the one on the diagonal.
  fill();
  change(32768);
  EXPECT_FALSE(kept(c, c));
  EXPECT_FALSE(kept(c + 32, c));
  EXPECT_TRUE(kept(c + 32, c + 32));
  // One level above the highest read: the surface bit of the voxel below it changes, so it is
  // read too; two above, nothing is.
  fill();
  change(levels.second + 1);
  EXPECT_FALSE(kept(c, c));
  fill();
  change(levels.second + 2);
  EXPECT_TRUE(kept(c, c));
  EXPECT_TRUE(kept(c + 32, c));
  // Below the lowest level read, nothing; at it, the prediction goes.
  fill();
  change(levels.first - 1);
  EXPECT_TRUE(kept(c, c));
  fill();
  change(levels.first);
  EXPECT_FALSE(kept(c, c));
  // A block keeps every level its predictions read: one more at 1.5 m widens it.
  fill();
  memo.insert({c, c, 1.5}, p);
  change(levels.second + 2);
  EXPECT_FALSE(kept(c, c));
}

TEST(PredictionMemo, AChangeAboveTheGroundKeepsTheGroundsPredictions) {
  Twins twins;
  TraversabilityMap &with = twins.with, &without = twins.without;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> xy(-7.0, 7.0);
  std::vector<std::array<double, 3>> ground;
  for (int i = 0; i < 3000; ++i) ground.push_back({xy(rng), xy(rng), 0.0});
  const int predicted = expectSameAnswers(with, without, ground, "filled");
  ASSERT_GT(predicted, 100);
  // A beam at 2.6 m over the deck and the rings around it: above every level a ground
  // prediction reads (below 1.2 m at 0.1 m with a 0.5 m clearance, 1.3 m with the surface bit).
  std::vector<octomap::point3d> beam;
  for (double x = -2.0; x <= 3.0; x += 0.05) beam.emplace_back(float(x), 0.3f, 2.6f);
  const PredictionMemo::Stats before = with.predictionMemoStats();
  test::addEndpoints(with, beam);
  test::addEndpoints(without, beam);
  const PredictionMemo::Stats after = with.predictionMemoStats();
  EXPECT_EQ(after.forgotten, before.forgotten) << "the beam made the memo forget the ground";
  expectSameAnswers(with, without, ground, "after the beam");
  EXPECT_GE(with.predictionMemoStats().hits - after.hits, static_cast<std::size_t>(predicted));
  // The same beam at 0.6 m is read by the ground's predictions around it.
  for (auto& p : beam) p.z() = 0.6f;
  test::addEndpoints(with, beam);
  test::addEndpoints(without, beam);
  EXPECT_GT(with.predictionMemoStats().forgotten, after.forgotten);
  expectSameAnswers(with, without, ground, "after a low beam");
}

}  // namespace
}  // namespace octotrav
