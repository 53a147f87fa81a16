// Integration tests: the real octotrav-server process and clients over Cyclone DDS on the
// loopback configuration, each test in its own domain (support/TestDomains.h).
#include <gtest/gtest.h>
#include <octomap/AbstractOcTree.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <thread>

#include "DdsTestSupport.h"
#include "octree_trav/TravOcTree.h"

namespace octotrav::test {
namespace {

using client::Point;
using client::ServiceError;
using client::State;
using client::Voxel;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using KeyTuple = std::tuple<uint16_t, uint16_t, uint16_t>;
KeyTuple keyOf(const Voxel& v) { return {v.key[0], v.key[1], v.key[2]}; }

bool sameVoxel(const Voxel& a, const Voxel& b) {
  auto eqf = [](float x, float y) { return (std::isnan(x) && std::isnan(y)) || x == y; };
  return a.found == b.found && a.state == b.state && eqf(a.t, b.t) && eqf(a.sigma2, b.sigma2) &&
         a.flags == b.flags;
}

/// Every surface voxel of the area of the test scenes, keyed by OctoMap key (all pages).
std::map<KeyTuple, Voxel> surfaceSnapshot(client::Client& c) {
  std::map<KeyTuple, Voxel> out;
  uint32_t offset = 0;
  for (;;) {
    auto page = c.queryBox({-3, -3, -1}, {3, 3, 1.5}, offset, 0);
    for (const auto& v : page.voxels) out[keyOf(v)] = v;
    if (!page.more) break;
    offset = page.next_offset;
  }
  return out;
}

TEST(DdsServer, ScanPublishedThenItsVoxelsQueried) {
  LiveServer s(kDomainScanQuery);
  s.insertFloor();
  auto answers = s.client->queryPoints({{0.0, 0.0, 0.0}, {0.5, -0.5, 0.1}, {50.0, 50.0, 0.0}});
  ASSERT_EQ(answers.size(), 3u);
  EXPECT_TRUE(answers[0].found);
  EXPECT_NEAR(answers[0].z, 0.0, 0.05);
  EXPECT_EQ(answers[0].state, State::kTraversable);
  EXPECT_LT(answers[0].t, 0.5f);
  EXPECT_TRUE(answers[1].found);
  EXPECT_NEAR(answers[1].x, 0.5, 0.05);
  // Outside the mapped area: unknown, the query point echoed.
  EXPECT_FALSE(answers[2].found);
  EXPECT_EQ(answers[2].state, State::kUnknown);
  EXPECT_DOUBLE_EQ(answers[2].x, 50.0);
  EXPECT_TRUE(std::isnan(answers[2].t));
}

TEST(DdsServer, UpdatesCarryExactlyTheChangedVoxels) {
  LiveServer s(kDomainUpdates);
  // One round trip first: the server has then seen this client's endpoints, the update
  // reader among them (a volatile topic sends nothing to a reader it does not know yet).
  s.client->stats();
  s.client->publishScan(flatFloorScan(), sensorAboveOrigin(), 1.0);
  auto first = s.client->nextUpdate(kCallTimeoutS);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->revision, 1u);
  // The first scan changes every surface voxel there is.
  auto before = surfaceSnapshot(*s.client);
  ASSERT_FALSE(before.empty());
  std::set<KeyTuple> first_keys;
  for (const auto& v : first->voxels) {
    if (v.found) first_keys.insert(keyOf(v));
  }
  for (const auto& [k, v] : before) EXPECT_TRUE(first_keys.count(k)) << "missing from update";

  // A box on the floor changes the voxels around it, not the far floor.
  s.client->publishScan(boxTopScan(1.0, 1.4, 1.0, 1.4, 0.3), sensorAboveOrigin(), 2.0);
  auto second = s.client->nextUpdate(kCallTimeoutS);
  ASSERT_TRUE(second.has_value());
  EXPECT_EQ(second->revision, 2u);
  auto after = surfaceSnapshot(*s.client);
  std::set<KeyTuple> changed;
  for (const auto& [k, v] : after) {
    auto it = before.find(k);
    if (it == before.end() || !sameVoxel(it->second, v)) changed.insert(k);
  }
  for (const auto& [k, v] : before) {
    if (!after.count(k)) changed.insert(k);
  }
  std::set<KeyTuple> reported;
  for (const auto& v : second->voxels) reported.insert(keyOf(v));
  EXPECT_FALSE(changed.empty());
  EXPECT_LT(changed.size(), before.size() / 2) << "a local change must stay local";
  EXPECT_EQ(reported, changed);
  // Every reported voxel carries its new state.
  for (const auto& v : second->voxels) {
    auto it = after.find(keyOf(v));
    if (it != after.end()) {
      EXPECT_TRUE(sameVoxel(it->second, v));
    }
  }
}

TEST(DdsServer, SaveLoadAndTheFileReadBackByOctomap) {
  LiveServer s(kDomainSaveLoad);
  s.insertFloor();
  const std::string path = s.dir.file("saved.ot");
  EXPECT_EQ(s.client->save(path), path);
  {
    std::unique_ptr<octomap::AbstractOcTree> tree(octomap::AbstractOcTree::read(path));
    ASSERT_NE(tree, nullptr);
    auto* trav = dynamic_cast<TravOcTree*>(tree.get());
    ASSERT_NE(trav, nullptr) << "tree type " << tree->getTreeType();
    EXPECT_GT(trav->getNumLeafNodes(), 100u);
  }
  const auto full = s.client->queryPoints({{0, 0, 0}}).front();
  s.client->clear();
  EXPECT_FALSE(s.client->queryPoints({{0, 0, 0}}).front().found);
  const uint64_t surface = s.client->load(path);
  EXPECT_GT(surface, 100u);
  const auto again = s.client->queryPoints({{0, 0, 0}}).front();
  EXPECT_TRUE(again.found);
  EXPECT_EQ(again.key, full.key);
  EXPECT_FLOAT_EQ(again.t, full.t);
  EXPECT_EQ(s.client->stats().surface_voxels, surface);
}

TEST(DdsServer, EveryRequestKindIsAnswered) {
  LiveServer s(kDomainEveryRequest, {});
  s.insertFloor();
  EXPECT_EQ(s.client->queryPoints({{0, 0, 0}}).size(), 1u);
  const auto column = s.client->queryColumn(0.3, 0.3);
  ASSERT_EQ(column.size(), 1u);
  EXPECT_NEAR(column[0].z, 0.0, 0.05);
  const auto page = s.client->queryBox({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5});
  EXPECT_GT(page.total, 300u);
  EXPECT_EQ(page.voxels.size(), page.total);
  EXPECT_FALSE(page.more);
  const auto cost = s.client->pathCost({{-1, 0, 0}, {1, 0, 0}});
  EXPECT_NEAR(cost.length, 2.0, 1e-9);
  EXPECT_GE(cost.samples, 40u);
  EXPECT_FALSE(cost.blocked);
  EXPECT_LT(cost.max_t, 0.5);
  EXPECT_GE(cost.cost, 0.0);
  EXPECT_LT(cost.cost, 1.0);
  const auto grid = s.client->grid2d(0.0);
  EXPECT_GT(grid.width, 70u);
  EXPECT_EQ(grid.data.size(), std::size_t{grid.width} * grid.rows);
  EXPECT_NEAR(grid.resolution, 0.05, 1e-9);
  const std::string path = s.dir.file("every.ot");
  EXPECT_EQ(s.client->save(path), path);
  EXPECT_GT(s.client->load(path), 0u);
  const auto stats = s.client->stats();
  EXPECT_EQ(stats.scans, 1u);
  EXPECT_GT(stats.traversable, 0u);
  s.client->clear();
  EXPECT_EQ(s.client->stats().surface_voxels, 0u);
}

TEST(DdsServer, BadArgumentsAreAnsweredWithTheirError) {
  LiveServer s(kDomainBadArguments);
  s.insertFloor();
  const uint64_t rev = s.client->stats().revision;
  auto expectError = [](auto&& call, const std::string& needle) {
    try {
      call();
      ADD_FAILURE() << "no error for " << needle;
    } catch (const ServiceError& e) {
      EXPECT_NE(e.status(), 0);
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  auto& c = *s.client;
  expectError([&] { c.queryPoints({{0, 0, 0}, {kNaN, 0, 0}}); }, "not finite");
  expectError([&] { c.queryPoints({{1e7, 0, 0}}); }, "outside the octree's range");
  expectError([&] { c.queryBox({1, 1, 1}, {0, 0, 0}); }, "is above");
  expectError([&] { c.queryColumn(kNaN, 0); }, "not finite");
  expectError([&] { c.pathCost({}); }, "no points");
  expectError([&] { c.grid2d(kNaN); }, "height is not finite");
  expectError([&] { c.grid2d(0.0, std::array<double, 4>{-500, -500, 500, 500}); }, "cells");
  expectError([&] { c.save(""); }, "no path given");
  expectError([&] { c.load(s.dir.file("missing.ot")); }, "missing.ot");
  const std::string text = s.dir.file("not_a_map.ot");
  std::ofstream(text) << "this is not an octree\n";
  expectError([&] { c.load(text); }, "not_a_map.ot");
  // Nothing of it changed the map, and the server is still there.
  const auto stats = c.stats();
  EXPECT_EQ(stats.revision, rev);
  EXPECT_GT(stats.surface_voxels, 0u);
  EXPECT_GE(stats.refused.at("nonfinite_point"), 2u);
  EXPECT_GE(stats.refused.at("bad_map_file"), 2u);
  EXPECT_FALSE(stats.last_error.empty());
  EXPECT_TRUE(s.server->running());
}

TEST(DdsServer, BadInputsAreRefusedCountedAndLeaveTheMapAlone) {
  LiveServer s(kDomainBadInputs);
  s.insertFloor(10.0);
  auto& c = *s.client;
  const auto before = c.stats();
  client::Pose tilted = sensorAboveOrigin();
  tilted.qw = 0.5;  // not unit length
  c.publishScan(boxTopScan(0, 0.5, 0, 0.5, 0.3), tilted, 11.0);
  c.publishScan(boxTopScan(0, 0.5, 0, 0.5, 0.3), sensorAboveOrigin(), 2.0);  // far too old
  client::Pose bad_pose;
  bad_pose.qx = 1.0;
  bad_pose.qw = 1.0;
  c.publishPose(bad_pose, 11.0);
  c.publishTactile("00:00:00:00:00:00", 15, 15, std::vector<float>(225, 1.0f), 11.0);
  c.publishFlippers({0.1, kNaN, 0.0, 0.0}, 11.0);
  c.publishPose(sensorAboveOrigin(), 12.0);
  // Waits until every sample has been handled: each topic is read in its own order, so a pose
  // published last can be counted before a scan published first.
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(kCallTimeoutS);
  const auto handled = [](client::Stats& st) {
    return st.poses >= 1 && st.refused["bad_quaternion"] >= 2 &&
           st.refused["stamp_out_of_order"] >= 1 && st.refused["unknown_module"] >= 1 &&
           st.refused["bad_flipper_angle"] >= 1;
  };
  auto stats = c.stats();
  while (!handled(stats) && std::chrono::steady_clock::now() < deadline) stats = c.stats();
  EXPECT_EQ(stats.poses, 1u);
  EXPECT_EQ(stats.revision, before.revision);
  EXPECT_EQ(stats.surface_voxels, before.surface_voxels);
  EXPECT_EQ(stats.refused["bad_quaternion"], 2u);
  EXPECT_EQ(stats.refused["stamp_out_of_order"], 1u);
  EXPECT_EQ(stats.refused["unknown_module"], 1u);
  EXPECT_EQ(stats.refused["bad_flipper_angle"], 1u);
  EXPECT_TRUE(s.server->running());
}

TEST(DdsServer, ReplyOverOneMebibyte) {
  LiveServer s(kDomainLargeReply);
  s.insertFloor();
  // 60 m x 60 m at 5 cm: 1201 x 1201 cells, 1.4 MB of grid.
  const auto grid = s.client->grid2d(0.0, std::array<double, 4>{-30, -30, 30, 30});
  EXPECT_GT(grid.data.size(), std::size_t{1} << 20);
  EXPECT_EQ(grid.data.size(), std::size_t{grid.width} * grid.rows);
  // The floor is in it, known space around it is not.
  const auto cell = [&](double x, double y) {
    const auto i = static_cast<std::size_t>((x - grid.origin_x) / grid.resolution);
    const auto j = static_cast<std::size_t>((y - grid.origin_y) / grid.resolution);
    return grid.data[j * grid.width + i];
  };
  EXPECT_GE(cell(0.01, 0.01), 0);
  EXPECT_LT(cell(0.01, 0.01), 50);
  EXPECT_EQ(cell(20.0, 20.0), -1);
}

TEST(DdsServer, BoxQueriesArePagedNeverTruncated) {
  LiveServer s(kDomainBoxPaging);
  s.insertFloor();
  const auto all = s.client->queryBox({-3, -3, -1}, {3, 3, 1});
  ASSERT_GT(all.total, 1000u);
  std::vector<Voxel> paged;
  uint32_t offset = 0;
  int pages = 0;
  for (;;) {
    auto page = s.client->queryBox({-3, -3, -1}, {3, 3, 1}, offset, 500);
    EXPECT_LE(page.voxels.size(), 500u);
    EXPECT_EQ(page.total, all.total);
    paged.insert(paged.end(), page.voxels.begin(), page.voxels.end());
    ++pages;
    if (!page.more) break;
    offset = page.next_offset;
  }
  EXPECT_EQ(pages, static_cast<int>((all.total + 499) / 500));
  ASSERT_EQ(paged.size(), all.voxels.size());
  for (std::size_t i = 0; i < paged.size(); ++i) EXPECT_EQ(paged[i].key, all.voxels[i].key);
}

TEST(DdsServer, TwoClientsAtOnceGetOnlyTheirOwnReplies) {
  LiveServer s(kDomainTwoClients);
  auto other = s.newClient();
  // Both start at sequence number 1: only the guid tells their replies apart.
  auto ask = [](client::Client& c, double x0, std::vector<std::vector<Voxel>>& out) {
    for (int i = 0; i < 40; ++i) {
      const double x = x0 + i;  // far from any voxel: the answer echoes the query point
      out.push_back(c.queryPoints({{x, 7.0, 0.0}, {x, 8.0, 0.0}}));
    }
  };
  std::vector<std::vector<Voxel>> a, b;
  std::thread ta([&] { ask(*s.client, 100.0, a); });
  std::thread tb([&] { ask(*other, 500.0, b); });
  ta.join();
  tb.join();
  ASSERT_EQ(a.size(), 40u);
  ASSERT_EQ(b.size(), 40u);
  for (int i = 0; i < 40; ++i) {
    ASSERT_EQ(a[i].size(), 2u);
    ASSERT_EQ(b[i].size(), 2u);
    EXPECT_DOUBLE_EQ(a[i][0].x, 100.0 + i);
    EXPECT_DOUBLE_EQ(b[i][0].x, 500.0 + i);
  }
  EXPECT_NE(s.client->guid(), other->guid());
}

TEST(DdsServer, KilledDuringAutosaveTheRestartedServerLoadsThePreviousMap) {
  TempDir dir;
  const std::string map = dir.file("auto.ot");
  uint64_t surface_saved = 0;
  {
    LiveServer s(kDomainKillDuringAutosave, {"--save-to", map, "--autosave", "0.05"});
    s.insertFloor();
    surface_saved = s.client->stats().surface_voxels;
    ASSERT_GT(surface_saved, 0u);
    // Wait until an autosave holds the floor, then keep the server saving and kill it.
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(kCallTimeoutS);
    bool saved = false;
    while (!saved && std::chrono::steady_clock::now() < deadline) {
      auto tree = TravOcTree::readFile(map);
      saved = tree && tree.value()->getNumLeafNodes() > 100;
    }
    ASSERT_TRUE(saved);
    // Saves run every 50 ms; a few more round trips put the kill at an arbitrary point.
    for (int i = 0; i < 5; ++i) s.client->stats();
    EXPECT_EQ(s.server->stop(SIGKILL), -SIGKILL);
  }
  auto tree = TravOcTree::readFile(map);
  ASSERT_TRUE(tree) << tree.status().message();
  // No temporary file is left looking like a map under the map's name.
  LiveServer again(kDomainKillDuringAutosave, {"--map", map});
  EXPECT_EQ(again.client->stats().surface_voxels, surface_saved);
  EXPECT_TRUE(again.client->queryPoints({{0, 0, 0}}).front().found);
}

TEST(DdsServer, SigtermSavesAtomicallyAndExitsZero) {
  TempDir dir;
  const std::string map = dir.file("on_exit.ot");
  LiveServer s(kDomainSignalSave, {"--save-to", map});
  s.insertFloor();
  const uint64_t surface = s.client->stats().surface_voxels;
  EXPECT_EQ(s.server->stop(SIGTERM), 0);
  auto tree = TravOcTree::readFile(map);
  ASSERT_TRUE(tree) << tree.status().message();
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos)
        << "left behind: " << entry.path();
  }
  LiveServer again(kDomainSignalSave, {"--map", map});
  EXPECT_EQ(again.client->stats().surface_voxels, surface);
  EXPECT_EQ(again.server->stop(SIGINT), 0);
}

TEST(DdsServer, AFileThatIsNotAMapIsRefusedAtStart) {
  TempDir dir;
  const std::string text = dir.file("text.ot");
  std::ofstream(text) << "# Octomap OcTree binary file\nid OcTree\nsize 3\nres nan\ndata\n";
  ServerProcess server(kDomainBadMapAtStart, {"--map", text}, dir.file("server.log"));
  EXPECT_EQ(server.wait(20.0), 2);
  std::ifstream log(dir.file("server.log"));
  const std::string message((std::istreambuf_iterator<char>(log)),
                            std::istreambuf_iterator<char>());
  EXPECT_NE(message.find("text.ot"), std::string::npos) << message;
}

TEST(DdsServer, AClientThatVanishesMidRequestDoesNotDisturbTheServer) {
  LiveServer s(kDomainVanishingClient);
  s.insertFloor();
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    execl(OCTOTRAV_VANISHING_CLIENT_PATH, OCTOTRAV_VANISHING_CLIENT_PATH,
          std::to_string(kDomainVanishingClient).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the vanishing client could not send its requests";
  // The server goes on answering, with the map intact.
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(s.client->queryPoints({{0, 0, 0}}).front().found);
  EXPECT_TRUE(s.server->running());
  EXPECT_EQ(s.server->stop(SIGTERM), 0);
}

TEST(DdsServer, TheFirstRequestOfAFreshClientIsAnsweredWithoutRetry) {
  TempDir dir;
  ServerProcess server(kDomainFirstRequest, {}, dir.file("server.log"));
  for (int i = 0; i < 5; ++i) {
    client::ClientOptions o;
    o.domain = kDomainFirstRequest;
    o.timeout_s = kCallTimeoutS;
    client::Client fresh(o);
    // No waitForServer and no retry: the call itself waits for its endpoints to match.
    EXPECT_EQ(fresh.nextSequenceNumber(), 1);
    EXPECT_NO_THROW(fresh.stats());
    EXPECT_EQ(fresh.nextSequenceNumber(), 2);
  }
}

TEST(DdsServer, ARetriedMutationIsNotAppliedTwice) {
  LiveServer s(kDomainRetriedMutation);
  s.insertFloor();
  auto& c = *s.client;
  const int64_t seq = c.nextSequenceNumber();
  c.clear();
  const uint64_t rev = c.lastRevision();
  s.insertFloor(2.0);
  // The same clear again under its old number: answered from the first time, not applied.
  c.setNextSequenceNumber(seq);
  c.clear();
  EXPECT_EQ(c.lastRevision(), rev);
  c.setNextSequenceNumber(seq + 100);
  EXPECT_GT(c.stats().surface_voxels, 0u);
  c.clear();
  EXPECT_GT(c.lastRevision(), rev);
  EXPECT_EQ(c.stats().surface_voxels, 0u);
}

TEST(DdsServer, TactileFramesMarkTheVoxelsUnderThePadTouched) {
#ifndef OCTOTRAV_HAVE_TACTILE
  GTEST_SKIP() << "the tactile layer is not built: the server refuses tactile frames";
#endif
  LiveServer s(kDomainTactile);
  s.insertFloor();
  auto& c = *s.client;
  const uint64_t rev = c.stats().revision;
  EXPECT_FALSE(c.queryPoints({{0, 0, 0}}).front().flags & client::kFlagTouched);
  // The chassis pad is 6 cm under base_link (config/robots/tracked_rescue.urdf): the base
  // 6 cm over the floor puts the pad on it. Raw 140 is above the threshold in every zone of the
  // calibration.
  client::Pose base;
  base.z = 0.06;
  c.publishPose(base, 20.0);
  c.publishFlippers({0.0, 0.0, 0.0, 0.0}, 20.0);
  c.publishTactile("02:0c:7a:00:00:01", 15, 15, std::vector<float>(225, 140.0f), 20.0);
  const auto st = s.waitForRevision(rev + 1);
  EXPECT_EQ(st.tactile_frames, 1u);
  EXPECT_GT(st.touched, 0u);
  const auto v = c.queryPoints({{0, 0, 0}}).front();
  EXPECT_TRUE(v.found);
  EXPECT_TRUE(v.flags & client::kFlagTouched);
  // A frame of the wrong size for its module is refused and changes nothing.
  // Waits for the refusal itself: a sample on another topic published after it is no barrier
  // (topics are read in their own order, and the pose's count can be read before the frame's).
  c.publishTactile("02:0c:7a:00:00:01", 4, 4, std::vector<float>(16, 70.0f), 20.5);
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(kCallTimeoutS);
  auto after = c.stats();
  while (after.refused["bad_frame_size"] == 0 && std::chrono::steady_clock::now() < deadline) {
    after = c.stats();
  }
  EXPECT_EQ(after.refused["bad_frame_size"], 1u);
  EXPECT_EQ(after.tactile_frames, 1u);
  EXPECT_EQ(after.revision, st.revision);
}

TEST(DdsServer, TheExamplePlannerPrintsThePathCost) {
  LiveServer s(kDomainExamplePlanner);
  s.insertFloor();
  const std::string cmd = std::string(OCTOTRAV_EXAMPLE_PLANNER_PATH) + " --domain " +
                          std::to_string(kDomainExamplePlanner) + " -1,0,0 1,0,0 2>&1";
  FILE* out = popen(cmd.c_str(), "r");
  ASSERT_NE(out, nullptr);
  std::string text;
  char buf[256];
  while (fgets(buf, sizeof buf, out) != nullptr) text += buf;
  const int rc = pclose(out);
  EXPECT_EQ(WEXITSTATUS(rc), 0) << text;
  EXPECT_NE(text.find("length 2.000 m"), std::string::npos) << text;
  EXPECT_NE(text.find(", free,"), std::string::npos) << text;
  EXPECT_NE(text.find("map revision 1"), std::string::npos) << text;
}

TEST(DdsServer, StatusTopicIsTransientLocal) {
  LiveServer s(kDomainStatusTopic);
  s.insertFloor();
  // A client that joins after the scan still gets the last status.
  auto late = s.newClient();
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(kCallTimeoutS);
  std::optional<client::Stats> st = late->latestStatus(kCallTimeoutS);
  while (st && st->revision < 1 && std::chrono::steady_clock::now() < deadline) {
    st = late->latestStatus(1.0);
  }
  ASSERT_TRUE(st.has_value());
  EXPECT_GE(st->revision, 1u);
  EXPECT_EQ(st->scans, 1u);
  EXPECT_NEAR(st->resolution, 0.05, 1e-9);
  EXPECT_GT(st->surface_voxels, 0u);
  EXPECT_LT(st->bounds_min.x, -1.5);
}

}  // namespace
}  // namespace octotrav::test
