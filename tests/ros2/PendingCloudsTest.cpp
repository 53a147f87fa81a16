#include "server/ros2/PendingClouds.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace octotrav::ros2 {
namespace {

PendingCloud cloud(const std::string& frame, double stamp, double arrived) {
  PendingCloud c;
  c.frame = frame;
  c.stamp_s = stamp;
  c.arrived_s = arrived;
  c.xyz = {1.f, 2.f, 3.f};
  return c;
}

struct Recorder {
  std::vector<double> ready, expired;
  std::vector<std::string> why;
  PendingClouds::Ready onReady() {
    return [this](PendingCloud&& c, const Rigid&) { ready.push_back(c.stamp_s); };
  }
  PendingClouds::Expired onExpired() {
    return [this](PendingCloud&& c, const std::string& w) {
      expired.push_back(c.stamp_s);
      why.push_back(w);
    };
  }
};

TEST(PendingClouds, WaitsForTheTransformThenRefusesAfterTheWait) {
  PendingClouds q(0.5, 8);
  Recorder rec;
  double known_until = 1.0;  // transforms known up to this stamp
  auto lookup = [&](const std::string&, double stamp) -> Result<Rigid> {
    if (stamp <= known_until) return Rigid{};
    return Status::notFound("no transform yet");
  };
  q.push(cloud("lidar", 1.0, 100.0), rec.onExpired());
  q.push(cloud("lidar", 2.0, 100.1), rec.onExpired());
  q.push(cloud("lidar", 3.0, 100.2), rec.onExpired());
  q.poll(100.2, lookup, rec.onReady(), rec.onExpired());
  EXPECT_EQ(rec.ready, (std::vector<double>{1.0}));
  EXPECT_TRUE(rec.expired.empty());
  EXPECT_EQ(q.size(), 2u);

  known_until = 2.0;  // the transform for the second one arrives in time
  q.poll(100.4, lookup, rec.onReady(), rec.onExpired());
  EXPECT_EQ(rec.ready, (std::vector<double>{1.0, 2.0}));

  q.poll(100.69, lookup, rec.onReady(), rec.onExpired());  // 0.49 s: still waiting
  EXPECT_TRUE(rec.expired.empty());
  q.poll(100.71, lookup, rec.onReady(), rec.onExpired());
  EXPECT_EQ(rec.expired, (std::vector<double>{3.0}));
  EXPECT_EQ(rec.why[0], "no transform yet");
  EXPECT_TRUE(q.empty());
}

TEST(PendingClouds, AWaitingCloudHoldsBackLaterOnes) {
  PendingClouds q(1.0, 8);
  Recorder rec;
  auto lookup = [&](const std::string& frame, double) -> Result<Rigid> {
    if (frame == "known") return Rigid{};
    return Status::notFound("unknown frame");
  };
  q.push(cloud("unknown", 1.0, 0.0), rec.onExpired());
  q.push(cloud("known", 2.0, 0.5), rec.onExpired());
  q.poll(0.6, lookup, rec.onReady(), rec.onExpired());
  EXPECT_TRUE(rec.ready.empty());  // kept in order behind the first
  q.poll(1.1, lookup, rec.onReady(), rec.onExpired());
  EXPECT_EQ(rec.expired, (std::vector<double>{1.0}));
  EXPECT_EQ(rec.ready, (std::vector<double>{2.0}));
}

TEST(PendingClouds, AFullQueueDropsTheOldest) {
  PendingClouds q(10.0, 2);
  Recorder rec;
  q.push(cloud("a", 1.0, 0.0), rec.onExpired());
  q.push(cloud("a", 2.0, 0.0), rec.onExpired());
  q.push(cloud("a", 3.0, 0.0), rec.onExpired());
  EXPECT_EQ(rec.expired, (std::vector<double>{1.0}));
  EXPECT_NE(rec.why[0].find("more than 2 clouds"), std::string::npos);
  EXPECT_EQ(q.size(), 2u);
}

}  // namespace
}  // namespace octotrav::ros2
