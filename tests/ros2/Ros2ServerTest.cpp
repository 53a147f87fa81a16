// The real octotrav-server with ROS 2's standard messages over loopback: a PointCloud2 with its
// pose from TF (or a PoseStamped topic) goes into the map, OccupancyGrids and a MarkerArray come
// out; clouds without a transform or with an unreadable layout are refused and counted. And one
// service called with raw CDR bytes, as a ROS 2 client sends them.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "DdsTestSupport.h"
#include "OctoTravSrvs.h"
#include "octotrav_wire/Names.h"
#include "octotrav_wire/QosProfiles.h"
#include "support/RawDds.h"
#include "support/TestDomains.h"
#include "support/RosSide.h"
#include "support/StdCdr.h"

namespace octotrav::test {
namespace {

constexpr double kWaitS = 60.0;  // generous for sanitizer builds; met conditions end it early

const dds_topic_descriptor_t* const kTfDesc = &tf2_msgs_msg_dds__TFMessage__desc;
const dds_topic_descriptor_t* const kCloudDesc = &sensor_msgs_msg_dds__PointCloud2__desc;
const dds_topic_descriptor_t* const kGridDesc = &nav_msgs_msg_dds__OccupancyGrid__desc;
const dds_topic_descriptor_t* const kMarkersDesc = &visualization_msgs_msg_dds__MarkerArray__desc;

/// Waits for one sample on a reader. @return false on timeout
template <typename T>
bool takeOne(dds_entity_t reader, const dds_topic_descriptor_t* desc, T& out, double timeout_s) {
  std::vector<T> got;
  const bool ok = RosSide::waitFor(timeout_s, [&] { return takeAll(reader, got, desc) > 0; });
  if (!ok) return false;
  for (std::size_t i = 0; i + 1 < got.size(); ++i)
    dds_sample_free(&got[i], desc, DDS_FREE_CONTENTS);
  out = got.back();  // the newest; the caller frees it
  return true;
}

/// The server reads clouds best effort (as sensor drivers send them): a cloud sent before the
/// server has discovered our writer is lost, as it would be from a ROS 2 LiDAR driver. So the
/// cloud is sent again, as a sensor would, until `seen` says the server has taken it; the wait
/// between sends is longer than the server's --tf-wait so that no cloud is counted twice.
template <typename F>
bool publishUntil(dds_entity_t writer, const Cloud& c, double resend_s, F&& seen) {
  for (int i = 0; i < 20; ++i) {
    publishCloud(writer, c);
    if (RosSide::waitFor(resend_s, seen)) return true;
  }
  return false;
}

uint64_t refused(const client::Stats& s, const std::string& reason) {
  auto it = s.refused.find(reason);
  return it == s.refused.end() ? 0 : it->second;
}

/// The robot of these tests: map -> odom (static), odom -> base_link (moving), base_link ->
/// velodyne (static, 1 m up). At stamp 100 the sensor is at (0.5, 0, 1) in the map.
void publishRobotTf(RosSide& ros, dds_entity_t tf_static, dds_entity_t tf) {
  publishTf(tf_static, {{"map", "odom", 0, {0.5, 0, 0}, {1, 0, 0, 0}},
                        {"base_link", "velodyne", 0, {0, 0, 1}, {1, 0, 0, 0}}});
  // Interpolated halfway between the two: base_link at the origin of odom at stamp 100.
  publishTf(tf, {{"odom", "base_link", 99.9, {-0.1, 0, 0}, {1, 0, 0, 0}},
                 {"odom", "base_link", 100.1, {0.1, 0, 0}, {1, 0, 0, 0}}});
  (void)ros;
}

TEST(Ros2Server, CloudWithTfBecomesGridAndMarkers) {
  LiveServer s(kDomainRos2Grid, {"--cloud-topic", "velodyne_points", "--floors", "ground:0,upper:3",
                                 "--grid-rate", "10", "--marker-rate", "10", "--tf-wait", "2"});
  RosSide ros(s.domain);
  const dds_entity_t tf_static = ros.writer(kTfDesc, "rt/tf_static", true);
  const dds_entity_t tf = ros.writer(kTfDesc, "rt/tf", false);
  const dds_entity_t cloud = ros.writer(kCloudDesc, "rt/velodyne_points", false);
  const dds_entity_t ground = ros.reader(kGridDesc, "rt/octotrav/grid/ground", true);
  const dds_entity_t upper = ros.reader(kGridDesc, "rt/octotrav/grid/upper", true);
  const dds_entity_t markers = ros.reader(kMarkersDesc, "rt/octotrav/markers", true);
  for (dds_entity_t w : {tf_static, tf, cloud}) ASSERT_TRUE(RosSide::waitMatched(w, kWaitS));
  for (dds_entity_t r : {ground, upper, markers}) {
    ASSERT_TRUE(RosSide::waitReaderMatched(r, kWaitS));
  }

  publishRobotTf(ros, tf_static, tf);
  ASSERT_TRUE(publishUntil(cloud, {"velodyne", 100.0, floorPoints(1.5, 0.025, -1.0f)}, 3.0,
                           [&] { return s.client->stats().revision >= 1; }));
  const client::Stats st = s.waitForRevision(1);
  ASSERT_GE(st.scans, 1u) << st.last_error;

  nav_msgs_msg_dds__OccupancyGrid_ g{};
  ASSERT_TRUE(takeOne(ground, kGridDesc, g, kWaitS)) << "no OccupancyGrid for floor ground";

  EXPECT_STREQ(g.header_.frame_id_, "map");
  EXPECT_FLOAT_EQ(g.info_.resolution_, static_cast<float>(st.resolution));
  EXPECT_DOUBLE_EQ(g.info_.origin_.position_.z_, 0.0);
  EXPECT_DOUBLE_EQ(g.info_.origin_.orientation_.w_, 1.0);
  // The floor spans x in [-1, 2], y in [-1.5, 1.5] in the map (the sensor at x = 0.5).
  const double res = st.resolution;
  EXPECT_NEAR(g.info_.origin_.position_.x_, -1.0, 3 * res);
  EXPECT_NEAR(g.info_.origin_.position_.y_, -1.5, 3 * res);
  EXPECT_NEAR(g.info_.width_ * res, 3.0, 4 * res);
  EXPECT_NEAR(g.info_.height_ * res, 3.0, 4 * res);
  ASSERT_EQ(g.data_._length, g.info_.width_ * g.info_.height_);

  // Cell for cell the map's own 2D projection (the grid2d service).
  const client::Grid expected = s.client->grid2d(0.0);
  ASSERT_EQ(expected.revision, st.revision);
  ASSERT_EQ(expected.width, g.info_.width_);
  ASSERT_EQ(expected.rows, g.info_.height_);
  EXPECT_DOUBLE_EQ(expected.origin_x, g.info_.origin_.position_.x_);
  EXPECT_DOUBLE_EQ(expected.origin_y, g.info_.origin_.position_.y_);
  EXPECT_EQ(0, std::memcmp(expected.data.data(), g.data_._buffer, expected.data.size()));

  // The values are docs/design.md section 2's: round(100 t) where known, -1 elsewhere.
  const auto answers = s.client->queryPoints({{0.5, 0.0, 0.0}, {1.5, 1.0, 0.0}, {10, 10, 0}});
  int known = 0;
  for (const auto& a : answers) {
    const double qx = a.found ? a.x : 0.5, qy = a.found ? a.y : 0.0;
    const long ix = std::lround(std::floor((qx - g.info_.origin_.position_.x_) / res));
    const long iy = std::lround(std::floor((qy - g.info_.origin_.position_.y_) / res));
    if (!a.found) continue;
    ASSERT_TRUE(ix >= 0 && iy >= 0 && ix < long(g.info_.width_) && iy < long(g.info_.height_));
    const int8_t v = g.data_._buffer[iy * g.info_.width_ + ix];
    if (a.state == client::State::kUnknown) {
      EXPECT_EQ(v, -1);
    } else {
      EXPECT_EQ(v, std::lround(100.0 * a.t)) << "at " << a.x << ", " << a.y;
      ++known;
    }
  }
  EXPECT_EQ(known, 2) << "the middle of a flat floor is known";
  int unknown_cells = 0, free_cells = 0;
  for (uint32_t i = 0; i < g.data_._length; ++i) {
    unknown_cells += g.data_._buffer[i] == -1;
    free_cells += g.data_._buffer[i] >= 0 && g.data_._buffer[i] < 50;
  }
  EXPECT_GT(free_cells, static_cast<int>(g.data_._length / 2)) << "a flat floor is traversable";

  // 3 m above the floor no surface voxel is within the clearance: all unknown.
  nav_msgs_msg_dds__OccupancyGrid_ u{};
  ASSERT_TRUE(takeOne(upper, kGridDesc, u, kWaitS)) << "no OccupancyGrid for floor upper";
  EXPECT_DOUBLE_EQ(u.info_.origin_.position_.z_, 3.0);
  ASSERT_GT(u.data_._length, 0u);
  for (uint32_t i = 0; i < u.data_._length; ++i) ASSERT_EQ(u.data_._buffer[i], -1) << i;

  // Markers: every surface voxel a cube, coloured by cost; no touched voxel yet.
  visualization_msgs_msg_dds__MarkerArray_ m{};
  ASSERT_TRUE(takeOne(markers, kMarkersDesc, m, kWaitS)) << "no MarkerArray";
  ASSERT_EQ(m.markers_._length, 2u);
  const auto& surf = m.markers_._buffer[0];
  EXPECT_STREQ(surf.header_.frame_id_, "map");
  EXPECT_STREQ(surf.ns_, "octotrav_surface");
  EXPECT_EQ(surf.type_, 6);    // CUBE_LIST
  EXPECT_EQ(surf.action_, 0);  // ADD
  EXPECT_DOUBLE_EQ(surf.scale_.x_, res);
  EXPECT_EQ(surf.points_._length, st.surface_voxels);
  ASSERT_EQ(surf.colors_._length, surf.points_._length);
  uint32_t green = 0;
  for (uint32_t i = 0; i < surf.points_._length; ++i) {
    EXPECT_NEAR(surf.points_._buffer[i].z_, 0.0, res);
    const auto& c = surf.colors_._buffer[i];
    green += c.g_ == 1.f && c.b_ == 0.f && c.r_ < 1.f;
  }
  EXPECT_GT(green, surf.points_._length / 2);
  const auto& touched = m.markers_._buffer[1];
  EXPECT_STREQ(touched.ns_, "octotrav_touched");
  EXPECT_EQ(touched.action_, 2);  // DELETE: no touched voxels

  // Nothing changes: nothing more is published (10 Hz would give about 10 samples).
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  std::vector<nav_msgs_msg_dds__OccupancyGrid_> more;
  EXPECT_EQ(takeAll(ground, more, kGridDesc), 0);
  std::vector<visualization_msgs_msg_dds__MarkerArray_> more_markers;
  EXPECT_EQ(takeAll(markers, more_markers, kMarkersDesc), 0);
  for (auto& x : more) dds_sample_free(&x, kGridDesc, DDS_FREE_CONTENTS);
  for (auto& x : more_markers) dds_sample_free(&x, kMarkersDesc, DDS_FREE_CONTENTS);

  // A new cloud changes the map: a new grid follows, within the rate. Its delay is printed.
  const auto t0 = std::chrono::steady_clock::now();
  nav_msgs_msg_dds__OccupancyGrid_ g2{};
  ASSERT_TRUE(publishUntil(cloud, {"velodyne", 100.05, floorPoints(1.5, 0.025, -1.0f)}, 3.0,
                           [&] { return takeOne(ground, kGridDesc, g2, 0.01); }));
  const double cloud_to_grid_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("PointCloud2 of %u points to its OccupancyGrid (--grid-rate 10): %.0f ms\n",
              121u * 121u, cloud_to_grid_ms);
  dds_sample_free(&g2, kGridDesc, DDS_FREE_CONTENTS);

  // A reader that joins late still gets the last grid (transient-local, as RViz2 needs).
  RosSide late(s.domain);
  const dds_entity_t late_ground = late.reader(kGridDesc, "rt/octotrav/grid/ground", true);
  nav_msgs_msg_dds__OccupancyGrid_ lg{};
  ASSERT_TRUE(takeOne(late_ground, kGridDesc, lg, kWaitS)) << "late reader got no grid";
  EXPECT_EQ(lg.data_._length, g.data_._length);

  dds_sample_free(&g, kGridDesc, DDS_FREE_CONTENTS);
  dds_sample_free(&u, kGridDesc, DDS_FREE_CONTENTS);
  dds_sample_free(&lg, kGridDesc, DDS_FREE_CONTENTS);
  dds_sample_free(&m, kMarkersDesc, DDS_FREE_CONTENTS);
}

TEST(Ros2Server, CloudsWithoutTransformOrReadableLayoutAreRefusedAndCounted) {
  LiveServer s(kDomainRos2NoTransform,
               {"--cloud-topic", "/lidar/points", "--floors", "ground:0", "--tf-wait", "0.3"});
  RosSide ros(s.domain);
  const dds_entity_t tf_static = ros.writer(kTfDesc, "rt/tf_static", true);
  const dds_entity_t tf = ros.writer(kTfDesc, "rt/tf", false);
  const dds_entity_t cloud = ros.writer(kCloudDesc, "rt/lidar/points", false);
  for (dds_entity_t w : {tf_static, tf, cloud}) ASSERT_TRUE(RosSide::waitMatched(w, kWaitS));
  publishRobotTf(ros, tf_static, tf);
  const auto pts = floorPoints(1.0, 0.05, -1.0f);

  // A frame nobody publishes, and a stamp after the last transform (never extrapolated).
  client::Stats st;
  ASSERT_TRUE(publishUntil(cloud, {"camera", 100.0, pts}, 2.0, [&] {
    st = s.client->stats();
    return refused(st, "no_transform") >= 1;
  })) << st.last_error;
  EXPECT_NE(st.last_error.find("'camera'"), std::string::npos) << st.last_error;
  ASSERT_TRUE(publishUntil(cloud, {"velodyne", 105.0, pts}, 2.0, [&] {
    st = s.client->stats();
    return refused(st, "no_transform") >= 2;
  })) << st.last_error;
  EXPECT_EQ(refused(st, "no_transform"), 2u);
  EXPECT_NE(st.last_error.find("no transform odom -> base_link at 105 s"), std::string::npos)
      << st.last_error;

  // x as FLOAT64: refused at once, naming the field.
  Cloud bad{"velodyne", 100.0, pts, 8};
  ASSERT_TRUE(publishUntil(cloud, bad, 2.0, [&] {
    st = s.client->stats();
    return refused(st, "bad_cloud") >= 1;
  }));
  EXPECT_NE(st.last_error.find("field 'x' is FLOAT64"), std::string::npos) << st.last_error;
  EXPECT_EQ(st.revision, 0u) << "a refused cloud never changes the map";
  EXPECT_EQ(st.scans, 0u);

  // A cloud without points is refused too (it would only make a new revision).
  ASSERT_TRUE(publishUntil(cloud, {"velodyne", 100.0, {}}, 2.0, [&] {
    st = s.client->stats();
    return refused(st, "bad_cloud") >= 2;
  }));
  EXPECT_NE(st.last_error.find("has no points"), std::string::npos) << st.last_error;
  EXPECT_EQ(st.revision, 0u);

  // The server goes on: a cloud with its transform is taken.
  ASSERT_TRUE(publishUntil(cloud, {"velodyne", 100.0, pts}, 2.0,
                           [&] { return s.client->stats().revision >= 1; }));
  st = s.waitForRevision(1);
  EXPECT_EQ(st.scans, 1u);
  EXPECT_EQ(refused(st, "no_transform"), 2u);
}

TEST(Ros2Server, PoseFromAPoseStampedTopic) {
  LiveServer s(kDomainRos2PoseTopic, {"--cloud-topic", "points", "--pose-topic", "robot/pose",
                                      "--pose-frame", "lidar", "--tf-wait", "2"});
  RosSide ros(s.domain);
  const dds_entity_t pose =
      ros.writer(&geometry_msgs_msg_dds__PoseStamped__desc, "rt/robot/pose", false);
  const dds_entity_t cloud = ros.writer(kCloudDesc, "rt/points", false);
  for (dds_entity_t w : {pose, cloud}) ASSERT_TRUE(RosSide::waitMatched(w, kWaitS));
  char map[] = "map";
  auto publishPoses = [&] {
    for (double stamp : {5.0, 6.0}) {
      geometry_msgs_msg_dds__PoseStamped_ p{};
      p.header_.stamp_ = stampOf(stamp);
      p.header_.frame_id_ = map;
      p.pose_.position_ = {stamp - 4.0, 1.0, 1.0};  // x 1 at 5 s, 2 at 6 s
      p.pose_.orientation_.w_ = 1.0;
      dds::ddsCheck(dds_write(pose, &p), "dds_write");
    }
  };
  // The pose topic is read best effort too: poses and cloud are sent again, as a robot would,
  // until the cloud is in the map.
  bool inserted = false;
  for (int i = 0; i < 20 && !inserted; ++i) {
    publishPoses();
    publishCloud(cloud, {"lidar", 5.5, floorPoints(0.5, 0.025, -1.0f)});
    inserted = RosSide::waitFor(3.0, [&] { return s.client->stats().revision >= 1; });
  }
  ASSERT_TRUE(inserted);
  const client::Stats st = s.waitForRevision(1);
  EXPECT_GE(st.scans, 1u) << st.last_error;
  // The sensor was at x = 1.5 (interpolated): the floor covers x in [1, 2], not [-0.5, 0.5].
  const auto a = s.client->queryPoints({{1.9, 1.0, 0.0}, {-0.4, 0.0, 0.0}});
  EXPECT_TRUE(a[0].found);
  EXPECT_FALSE(a[1].found);
}

// Voxels a tactile pad touched get a blue plate in the second marker.
TEST(Ros2Server, TouchedVoxelsAreMarked) {
#ifndef OCTOTRAV_HAVE_TACTILE
  GTEST_SKIP() << "the tactile layer is not built: the server refuses tactile frames";
#endif
  LiveServer s(kDomainRos2Touched, {"--marker-rate", "10"});
  RosSide ros(s.domain);
  const dds_entity_t markers = ros.reader(kMarkersDesc, "rt/octotrav/markers", true);
  ASSERT_TRUE(RosSide::waitReaderMatched(markers, kWaitS));
  s.insertFloor();
  auto& c = *s.client;
  const uint64_t rev = c.stats().revision;
  // As dds.DdsServer.TactileFramesMarkTheVoxelsUnderThePadTouched: the chassis pad on the floor.
  client::Pose base;
  base.z = 0.06;
  c.publishPose(base, 20.0);
  c.publishFlippers({0.0, 0.0, 0.0, 0.0}, 20.0);
  c.publishTactile("02:0c:7a:00:00:01", 15, 15, std::vector<float>(225, 140.0f), 20.0);
  const client::Stats st = s.waitForRevision(rev + 1);
  ASSERT_GT(st.touched, 0u);

  // The marker array of the touched revision: the last one sent.
  visualization_msgs_msg_dds__MarkerArray_ m{};
  bool found = false;
  ASSERT_TRUE(RosSide::waitFor(kWaitS, [&] {
    visualization_msgs_msg_dds__MarkerArray_ x{};
    if (!takeOne(markers, kMarkersDesc, x, 0.05)) return false;
    if (found) dds_sample_free(&m, kMarkersDesc, DDS_FREE_CONTENTS);
    m = x;
    found = true;
    return m.markers_._length == 2 && m.markers_._buffer[1].action_ == 0;
  })) << "no marker array with touched voxels";
  const auto& touched = m.markers_._buffer[1];
  EXPECT_STREQ(touched.ns_, "octotrav_touched");
  EXPECT_EQ(touched.type_, 6);
  EXPECT_EQ(touched.points_._length, st.touched);
  ASSERT_EQ(touched.colors_._length, touched.points_._length);
  EXPECT_FLOAT_EQ(touched.colors_._buffer[0].b_, 1.f);
  // On the top face of the floor's voxels (centres within a voxel of z = 0).
  for (uint32_t i = 0; i < touched.points_._length; ++i) {
    EXPECT_NEAR(touched.points_._buffer[i].z_, 0.0, 1.5 * st.resolution);
    EXPECT_LT(std::abs(touched.points_._buffer[i].x_), 0.5);
  }
  dds_sample_free(&m, kMarkersDesc, DDS_FREE_CONTENTS);

  // The map cleared: both markers deleted, so RViz shows nothing of the old map.
  c.clear();
  visualization_msgs_msg_dds__MarkerArray_ d{};
  found = false;
  ASSERT_TRUE(RosSide::waitFor(kWaitS, [&] {
    visualization_msgs_msg_dds__MarkerArray_ x{};
    if (!takeOne(markers, kMarkersDesc, x, 0.05)) return false;
    if (found) dds_sample_free(&d, kMarkersDesc, DDS_FREE_CONTENTS);
    d = x;
    found = true;
    return d.markers_._length == 2 && d.markers_._buffer[0].action_ == 2;
  })) << "no deletes after clear";
  EXPECT_STREQ(d.markers_._buffer[0].ns_, "octotrav_surface");
  EXPECT_EQ(d.markers_._buffer[1].action_, 2);
  EXPECT_STREQ(d.markers_._buffer[1].ns_, "octotrav_touched");
  dds_sample_free(&d, kMarkersDesc, DDS_FREE_CONTENTS);
}

// A ROS 2 client's request as bytes: the 16-byte request header (client guid, sequence number)
// then the fields; the reply, read as bytes, echoes the header before its own fields.
TEST(Ros2Server, QueryPointsAsRawBytesBothWays) {
  LiveServer s(kDomainRos2RawService);
  RosSide ros(s.domain);
  // The request type's sertype, learnt from a private topic of the same type.
  RawTopic probe(ros.participant(), &octotrav_msgs_srv_dds__QueryPoints_Request__desc,
                 "rq/octotrav_test/probe");
  octotrav_msgs_srv_dds__QueryPoints_Request_ dummy{};
  ASSERT_FALSE(probe.serialize(&dummy).empty());

  dds::DdsQos q;
  dds::QosProfiles::service(q);
  const std::string rq = dds::Names::request("query_points"),
                    rr = dds::Names::reply("query_points");
  const dds_entity_t rq_topic = dds::ddsCheck(
      dds_create_topic(ros.participant(), &octotrav_msgs_srv_dds__QueryPoints_Request__desc,
                       rq.c_str(), nullptr, nullptr),
      "dds_create_topic");
  const dds_entity_t rr_topic = dds::ddsCheck(
      dds_create_topic(ros.participant(), &octotrav_msgs_srv_dds__QueryPoints_Response__desc,
                       rr.c_str(), nullptr, nullptr),
      "dds_create_topic");
  const dds_entity_t writer =
      dds::ddsCheck(dds_create_writer(ros.participant(), rq_topic, q.get(), nullptr), "writer");
  const dds_entity_t reader =
      dds::ddsCheck(dds_create_reader(ros.participant(), rr_topic, q.get(), nullptr), "reader");
  ASSERT_TRUE(RosSide::waitMatched(writer, kWaitS));
  ASSERT_TRUE(RosSide::waitReaderMatched(reader, kWaitS));

  CdrWriter w;
  w.u64(0x1122334455667788ull);  // client guid
  w.i64(77);                     // sequence number
  w.count(1);
  w.f64(50.0);
  w.f64(50.0);
  w.f64(0.0);
  ASSERT_EQ(writeCdr(writer, probe.sertype(), w.bytes()), DDS_RETCODE_OK);

  std::vector<uint8_t> b;
  ASSERT_TRUE(takeCdr(reader, b, kWaitS)) << "no reply";
  ASSERT_GE(b.size(), 4u + 48u);
  EXPECT_EQ(b[0], 0x00);
  EXPECT_EQ(b[1], 0x01);  // XCDR1 little-endian
  const std::vector<uint8_t> body(b.begin() + 4, b.end());
  auto u32 = [&](std::size_t at) {
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= uint32_t{body[at + i]} << (8 * i);
    return v;
  };
  auto u64 = [&](std::size_t at) { return uint64_t{u32(at)} | (uint64_t{u32(at + 4)} << 32); };
  EXPECT_EQ(u64(0), 0x1122334455667788ull) << hex(b);
  EXPECT_EQ(u64(8), 77u);
  EXPECT_EQ(u32(16), 0u) << "status";
  EXPECT_EQ(u32(20), 1u) << "empty message: length 1 (the NUL)";
  EXPECT_EQ(body[24], 0u);
  EXPECT_EQ(u64(32), 0u) << "revision of an empty map";  // aligned to 8 after the string
  EXPECT_EQ(u32(40), 1u) << "one voxel";
  EXPECT_EQ(body[44], 0u) << "not found";
}

}  // namespace
}  // namespace octotrav::test
