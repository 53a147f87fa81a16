// The service's tactile input, without DDS: a frame with no contact is accepted and changes
// nothing (no revision, no refusal); one with contacts is a change. The service tells these
// apart, and a build without the tactile layer from one whose layer cannot fuse, by what the
// change and the build say, not by the words of a message.
#include <gtest/gtest.h>

#include <vector>

#include "FloorPatchScan.h"
#include "octree_trav/robot/RobotConfig.h"
#include "server/service/MapService.h"
#include "server/service/TactileInput.h"

namespace octotrav::server {
namespace {

uint64_t refusals(const ServiceStats& s) {
  uint64_t n = 0;
  for (const auto& [reason, count] : s.refused) n += count;
  return n;
}

TactileIn chassisFrame(float raw, double stamp_s) {
  TactileIn f;
  f.stamp_s = stamp_s;
  f.module_id = "02:0c:7a:00:00:01";  // the chassis pad of config/robots/tracked_rescue.yaml
  f.rows = 15;
  f.cols = 15;
  f.raw.assign(225, raw);
  return f;
}

TEST(MapServiceTactile, AFrameWithNoContactIsAcceptedAndChangesNothing) {
  auto params = robot::loadRobotConfig(robot::defaultRobotConfigPath());
  ASSERT_TRUE(params) << params.status().message();
  MapService service(*params, MapServiceConfig());
  ASSERT_TRUE(service.insertScan(test::floorPatch(-1.0, 1.0)));
  const uint64_t rev = service.revision();
  if (!TactileInput::built()) {
    EXPECT_FALSE(service.insertTactile(chassisFrame(140.f, 20.0)));
    EXPECT_EQ(service.stats().refused["tactile_layer_not_built"], 1u);
    return;
  }
  // The chassis pad is 6 cm under base_link: the base 6 cm over the floor puts it on the floor.
  // Poses and flipper angles around both frames' stamps.
  for (const double stamp_s : {20.0, 20.2}) {
    PoseStampedIn base;
    base.stamp_s = stamp_s;
    base.pose.z = 0.06;
    ASSERT_TRUE(service.setPose(base).isOk());
    FlippersIn flippers;
    flippers.stamp_s = stamp_s;
    ASSERT_TRUE(service.setFlippers(flippers).isOk());
  }

  // Raw 0 is below the threshold everywhere: no contact.
  auto none = service.insertTactile(chassisFrame(0.f, 20.0));
  ASSERT_TRUE(none) << none.status().message();
  EXPECT_EQ(none->revision, rev);
  EXPECT_TRUE(none->changed.empty());
  EXPECT_EQ(service.revision(), rev);
  EXPECT_EQ(service.stats().tactile_frames, 1u);
  EXPECT_EQ(refusals(service.stats()), 0u);

  // Raw 140 is above it in every zone: a change of its own.
  auto touched = service.insertTactile(chassisFrame(140.f, 20.1));
  ASSERT_TRUE(touched) << touched.status().message();
  EXPECT_EQ(touched->revision, rev + 1);
  EXPECT_FALSE(touched->changed.empty());
  EXPECT_EQ(service.stats().tactile_frames, 2u);
  EXPECT_EQ(refusals(service.stats()), 0u);
}

}  // namespace
}  // namespace octotrav::server
