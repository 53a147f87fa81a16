// The threads of a scan when the server chooses them (--threads auto): one while one keeps up
// with room to spare, two when one would be busy more than half the time between scans, with
// hysteresis; and the service feeding the policy from real scans.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "FloorPatchScan.h"
#include "octree_trav/RobotParams.h"
#include "server/service/MapService.h"
#include "server/service/ScanThreadPolicy.h"

namespace octotrav::server {
namespace {

constexpr int64_t kMs = 1000000;

/// Feeds `scans` scans arriving every period_ms, each busy for busy_ms on the threads chosen for
/// it (busy_ms(threads)); returns the threads chosen for the last.
template <typename Busy>
unsigned feed(ScanThreadPolicy& policy, int64_t& now, int scans, int64_t period_ms, Busy busy_ms) {
  unsigned threads = 0;
  for (int i = 0; i < scans; ++i) {
    now += period_ms * kMs;
    threads = policy.threadsFor(now);
    policy.finished(threads, busy_ms(threads) * kMs);
  }
  return threads;
}

TEST(ScanThreadPolicy, OneThreadWhileOneKeepsUp) {
  ScanThreadPolicy policy(2);
  int64_t now = 0;
  EXPECT_EQ(policy.threadsFor(now), 1u);  // nothing known yet
  policy.finished(1, 20 * kMs);
  for (int i = 0; i < 50; ++i) {
    now += 100 * kMs;
    ASSERT_EQ(policy.threadsFor(now), 1u) << "scan " << i;
    policy.finished(1, 20 * kMs);  // a fifth of the time between scans
  }
  EXPECT_NEAR(policy.periodNs(), 100.0 * kMs, 1.0);
  EXPECT_NEAR(policy.oneThreadNs(), 20.0 * kMs, 1.0);
}

TEST(ScanThreadPolicy, TwoThreadsWhenOneWouldBeBusyMoreThanHalfTheTime) {
  ScanThreadPolicy policy(2);
  int64_t now = 0;
  // 70 ms on one thread, 40 on two (72 ms of one thread's time), a scan every 100 ms.
  const auto slow = [](unsigned t) { return t == 1 ? int64_t{70} : int64_t{40}; };
  EXPECT_EQ(feed(policy, now, 3, 100, slow), 2u);
  for (int i = 0; i < 30; ++i) ASSERT_EQ(feed(policy, now, 1, 100, slow), 2u) << "scan " << i;
}

TEST(ScanThreadPolicy, BackToOneOnlyWellBelowHalf) {
  ScanThreadPolicy policy(2);
  int64_t now = 0;
  feed(policy, now, 10, 100, [](unsigned t) { return t == 1 ? int64_t{70} : int64_t{40}; });
  // 23 ms on two threads: 41 ms of one thread's time, between the two thresholds: stays on two.
  for (int i = 0; i < 30; ++i) {
    ASSERT_EQ(feed(policy, now, 1, 100, [](unsigned) { return int64_t{23}; }), 2u) << i;
  }
  // 10 ms on two (18 on one): back to one, and one stays (18 ms on one is below half).
  EXPECT_EQ(feed(policy, now, 10, 100, [](unsigned t) { return t == 1 ? int64_t{18} : 10; }), 1u);
  // From one, 41 ms on one thread is below half: stays on one.
  for (int i = 0; i < 30; ++i) {
    ASSERT_EQ(feed(policy, now, 1, 100, [](unsigned) { return int64_t{41}; }), 1u) << i;
  }
}

TEST(ScanThreadPolicy, APauseCountsAsAFewPeriodsOnly) {
  ScanThreadPolicy policy(2);
  int64_t now = 0;
  const auto busy = [](unsigned t) { return t == 1 ? int64_t{80} : int64_t{45}; };
  ASSERT_EQ(feed(policy, now, 10, 100, busy), 2u);
  // The robot stood for a minute: its next scan still runs on two threads.
  now += 60000 * kMs;
  EXPECT_EQ(policy.threadsFor(now), 2u);
  EXPECT_LE(policy.periodNs(), 200.0 * kMs);
}

TEST(ScanThreadPolicy, ScansBackToBackTakeEveryThread) {
  ScanThreadPolicy policy(4);
  int64_t now = 0;
  // A replay at full speed: each scan arrives as the last one is done.
  EXPECT_EQ(feed(policy, now, 5, 30, [](unsigned t) { return t == 1 ? int64_t{30} : 17; }), 4u);
}

TEST(ScanThreadPolicy, OneThreadAtMostStaysOne) {
  ScanThreadPolicy policy(1);
  int64_t now = 0;
  EXPECT_EQ(feed(policy, now, 10, 10, [](unsigned) { return int64_t{500}; }), 1u);
}

TEST(ScanThreadPolicy, TheServiceMeasuresItsScansWhenItChooses) {
  MapServiceConfig chooses;  // threads 0: chosen per scan
  ASSERT_EQ(chooses.threads, 0u);
  MapService service(RobotParams(), chooses);
  MapServiceConfig fixed;
  fixed.threads = 1;
  MapService one_thread(RobotParams(), fixed);
  for (int i = 0; i < 6; ++i) {
    for (MapService* s : {&service, &one_thread}) {
      auto r = s->insertScan(test::floorPatch(-1.0 + 0.4 * i, i));
      ASSERT_TRUE(r) << r.status().message();
    }
  }
  EXPECT_GT(service.scanThreads().periodNs(), 0.0);
  EXPECT_GT(service.scanThreads().oneThreadNs(), 0.0);
  EXPECT_EQ(one_thread.scanThreads().oneThreadNs(), 0.0);  // not consulted
  // Whatever the threads, the same map.
  std::vector<std::array<double, 3>> points;
  for (double x = -1.5; x <= 2.0; x += 0.05) points.push_back({x, 0.1, 0.0});
  auto a = service.queryPoints(points);
  auto b = one_thread.queryPoints(points);
  ASSERT_TRUE(a && b);
  int found = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto &u = a->voxels[i], &v = b->voxels[i];
    ASSERT_EQ(u.found, v.found) << i;
    found += u.found;
    if (!u.found) continue;
    EXPECT_EQ(u.key, v.key) << i;
    EXPECT_TRUE(u.t == v.t || (std::isnan(u.t) && std::isnan(v.t))) << i;
    EXPECT_TRUE(u.sigma2 == v.sigma2 || (std::isnan(u.sigma2) && std::isnan(v.sigma2))) << i;
  }
  EXPECT_GT(found, 20);
}

}  // namespace
}  // namespace octotrav::server
