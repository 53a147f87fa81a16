// The left-right scheme of the server's map: a query reads the last completed revision and
// does not wait while a change is being applied.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <thread>

#include "octree_trav/RobotParams.h"
#include "server/service/LeftRightMap.h"

namespace octotrav::server {
namespace {

std::unique_ptr<TraversabilityMap> emptyMap() {
  return std::make_unique<TraversabilityMap>(RobotParams());
}

TEST(LeftRightMap, AQueryDuringAChangeReadsTheLastRevisionWithoutWaiting) {
  LeftRightMap map(emptyMap(), emptyMap());
  std::promise<void> change_started, query_done;
  std::future<void> may_finish = query_done.get_future();
  std::thread writer([&] {
    Status s = map.write(
        [&](std::unique_ptr<TraversabilityMap>& m, bool first) {
          if (first) {
            change_started.set_value();
            // Holds the change open until the reader has been answered.
            if (may_finish.wait_for(std::chrono::seconds(30)) != std::future_status::ready) {
              return Status(StatusCode::kInternal, "reader never answered");
            }
          }
          m->clear();
          return Status::ok();
        },
        {});
    EXPECT_TRUE(s.isOk()) << s.message();
  });
  change_started.get_future().wait();
  // The writer is inside its change: the reader is answered from revision 0.
  EXPECT_EQ(map.revision(), 0u);
  query_done.set_value();
  writer.join();
  EXPECT_EQ(map.revision(), 1u);
}

TEST(LeftRightMap, ARefusedChangeLeavesBothCopiesAlone) {
  LeftRightMap map(emptyMap(), emptyMap());
  int calls = 0;
  Status s = map.write(
      [&](std::unique_ptr<TraversabilityMap>&, bool) {
        ++calls;
        return Status::invalid("refused");
      },
      {});
  EXPECT_FALSE(s.isOk());
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(map.revision(), 0u);
}

TEST(LeftRightMap, EveryChangeReachesBothCopies) {
  LeftRightMap map(emptyMap(), emptyMap());
  std::vector<const TraversabilityMap*> seen;
  for (int i = 0; i < 4; ++i) {
    Status s = map.write(
        [&](std::unique_ptr<TraversabilityMap>& m, bool) {
          seen.push_back(m.get());
          m->clear();
          return Status::ok();
        },
        {});
    ASSERT_TRUE(s.isOk());
  }
  ASSERT_EQ(seen.size(), 8u);
  for (std::size_t i = 0; i < seen.size(); i += 2) EXPECT_NE(seen[i], seen[i + 1]);
  // The copies alternate as the front.
  EXPECT_EQ(seen[0], seen[3]);
  EXPECT_EQ(map.revision(), 4u);
  map.read([](const TraversabilityMap& m, uint64_t r) {
    EXPECT_EQ(r, 4u);
    EXPECT_EQ(m.revision(), 4u);
    return 0;
  });
}

// A save folds pending scans in and writes the file with no other change in between.
TEST(LeftRightMap, HeldChangesWaitWhileTheHolderWritesAndReadersGoOn) {
  LeftRightMap map(emptyMap(), emptyMap());
  const LeftRightMap::Change clear = [](std::unique_ptr<TraversabilityMap>& m, bool) {
    m->clear();
    return Status::ok();
  };
  auto hold = map.holdChanges();
  ASSERT_TRUE(map.write(clear, {}).isOk());  // the holder itself may change the map
  EXPECT_EQ(map.revision(), 1u);
  std::atomic<bool> written{false};
  std::thread other([&] {
    EXPECT_TRUE(map.write(clear, {}).isOk());
    written = true;
  });
  // No way to see a thread wait but to give it time not to finish.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_FALSE(written);
  EXPECT_EQ(map.revision(), 1u);  // readers are answered meanwhile
  hold.unlock();
  other.join();
  EXPECT_TRUE(written);
  EXPECT_EQ(map.revision(), 2u);
}

}  // namespace
}  // namespace octotrav::server
