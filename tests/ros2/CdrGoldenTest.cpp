// Golden bytes: every ROS 2 standard type OctoTrav uses, and QueryPoints, serialised by Cyclone
// DDS and compared with bytes computed from the CDR rules (support/CdrWriter.h); then those
// bytes written raw into a DDS domain and read back as a typed sample.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "support/RawDds.h"
#include "support/TestDomains.h"
#include "support/StdCdr.h"

namespace octotrav::test {
namespace {

template <typename Seq, typename T>
Seq seqOf(std::vector<T>& v) {
  Seq s{};
  s._maximum = s._length = static_cast<uint32_t>(v.size());
  s._buffer = v.empty() ? nullptr : v.data();
  s._release = false;
  return s;
}

char* cstr(const char* s) { return const_cast<char*>(s); }

class CdrGolden : public ::testing::Test {
 protected:
  void SetUp() override {
    participant_ = dds::DdsEntity(dds::ddsCheck(
        dds_create_participant(kDomainCdrGolden, nullptr, nullptr), "dds_create_participant"));
  }

  /// Cyclone's bytes equal the CDR rules' bytes; those bytes, written raw, come back typed
  /// with the same content (compared through the independent encoder).
  template <typename T>
  void check(const dds_topic_descriptor_t* desc, const T& sample) {
    std::string name = desc->m_typename;
    for (char& c : name) c = c == ':' ? '_' : c;  // "::" is not allowed in a topic name
    RawTopic topic(participant_.get(), desc, "rt/octotrav_test/" + name);
    const std::vector<uint8_t> expected = encode(sample);
    const std::vector<uint8_t> actual = topic.serialize(&sample);
    EXPECT_EQ(hex(actual), hex(expected)) << desc->m_typename;

    ASSERT_TRUE(topic.writeRaw(expected)) << desc->m_typename << ": raw bytes refused";
    T got{};
    ASSERT_TRUE(topic.takeTyped(&got)) << desc->m_typename << ": no typed sample";
    EXPECT_EQ(hex(encode(got)), hex(expected)) << desc->m_typename;
    dds_sample_free(&got, desc, DDS_FREE_CONTENTS);
  }

  dds::DdsEntity participant_;
};

std_msgs_msg_dds__Header_ header(const char* frame) {
  std_msgs_msg_dds__Header_ h{};
  h.stamp_.sec_ = 1700000123;
  h.stamp_.nanosec_ = 456789012;
  h.frame_id_ = cstr(frame);
  return h;
}

geometry_msgs_msg_dds__Pose_ pose() {
  geometry_msgs_msg_dds__Pose_ p{};
  p.position_ = {1.5, -2.25, 0.125};
  p.orientation_ = {0.0, 0.0, std::sqrt(0.5), std::sqrt(0.5)};
  return p;
}

// The DDS type names are ROS 2's (rmw_cyclonedds matches topics by them).
TEST(Ros2TypeNames, AreTheNamesRmwCycloneddsUses) {
  const std::pair<const dds_topic_descriptor_t*, const char*> names[] = {
      {&builtin_interfaces_msg_dds__Time__desc, "builtin_interfaces::msg::dds_::Time_"},
      {&std_msgs_msg_dds__Header__desc, "std_msgs::msg::dds_::Header_"},
      {&std_msgs_msg_dds__ColorRGBA__desc, "std_msgs::msg::dds_::ColorRGBA_"},
      {&sensor_msgs_msg_dds__PointField__desc, "sensor_msgs::msg::dds_::PointField_"},
      {&sensor_msgs_msg_dds__PointCloud2__desc, "sensor_msgs::msg::dds_::PointCloud2_"},
      {&geometry_msgs_msg_dds__TransformStamped__desc,
       "geometry_msgs::msg::dds_::TransformStamped_"},
      {&tf2_msgs_msg_dds__TFMessage__desc, "tf2_msgs::msg::dds_::TFMessage_"},
      {&geometry_msgs_msg_dds__PoseStamped__desc, "geometry_msgs::msg::dds_::PoseStamped_"},
      {&nav_msgs_msg_dds__MapMetaData__desc, "nav_msgs::msg::dds_::MapMetaData_"},
      {&nav_msgs_msg_dds__OccupancyGrid__desc, "nav_msgs::msg::dds_::OccupancyGrid_"},
      {&visualization_msgs_msg_dds__Marker__desc, "visualization_msgs::msg::dds_::Marker_"},
      {&visualization_msgs_msg_dds__MarkerArray__desc,
       "visualization_msgs::msg::dds_::MarkerArray_"},
      {&octotrav_msgs_srv_dds__QueryPoints_Request__desc,
       "octotrav_msgs::srv::dds_::QueryPoints_Request_"},
  };
  for (const auto& [desc, name] : names) EXPECT_STREQ(desc->m_typename, name);
}

// The encoder itself against bytes worked out by hand, so that a shared mistake of the
// encoder and Cyclone cannot pass.
TEST(CdrWriterByHand, TimeHeaderColor) {
  builtin_interfaces_msg_dds__Time_ t{-2, 7};
  EXPECT_EQ(hex(encode(t)), "00 01 00 00 fe ff ff ff 07 00 00 00");
  std_msgs_msg_dds__Header_ h{};
  h.stamp_ = {1, 2};
  h.frame_id_ = cstr("map");
  // stamp (8), length 4 incl. NUL, "map\0".
  EXPECT_EQ(hex(encode(h)), "00 01 00 00 01 00 00 00 02 00 00 00 04 00 00 00\n6d 61 70 00");
  h.frame_id_ = cstr("ab");  // 15 bytes of body: one byte of padding, counted in the options
  EXPECT_EQ(hex(encode(h)), "00 01 00 01 01 00 00 00 02 00 00 00 03 00 00 00\n61 62 00 00");
  std_msgs_msg_dds__ColorRGBA_ c{1.0f, 0.0f, 0.5f, 1.0f};
  EXPECT_EQ(hex(encode(c)), "00 01 00 00 00 00 80 3f 00 00 00 00 00 00 00 3f\n00 00 80 3f");
  // A double after a 1-byte string body is aligned to 8 from the end of the header.
  geometry_msgs_msg_dds__TransformStamped_ ts{};
  ts.header_.stamp_ = {0, 0};
  ts.header_.frame_id_ = cstr("");
  ts.child_frame_id_ = cstr("b");
  ts.transform_.rotation_.w_ = 1.0;
  const std::vector<uint8_t> b = encode(ts);
  // 8 stamp + 4 len + 1 NUL = 13, 4 len + "b\0" = 19, pad to 24, 7 doubles.
  ASSERT_EQ(b.size(), 4u + 24u + 56u);
  EXPECT_EQ(b[4 + 8], 1u);              // empty frame_id: length 1
  EXPECT_EQ(b[4 + 13], 0u);             // padding before the next length
  EXPECT_EQ(b[4 + 16], 2u);             // "b" + NUL
  EXPECT_EQ(b[4 + 24 + 48 + 7], 0x3f);  // w = 1.0, last byte of the last double
}

TEST_F(CdrGolden, Time) {
  check(&builtin_interfaces_msg_dds__Time__desc, builtin_interfaces_msg_dds__Time_{12, 345});
}

TEST_F(CdrGolden, Header) {
  check(&std_msgs_msg_dds__Header__desc, header("velodyne"));
  check(&std_msgs_msg_dds__Header__desc, header(""));
}

TEST_F(CdrGolden, ColorRGBA) {
  check(&std_msgs_msg_dds__ColorRGBA__desc, std_msgs_msg_dds__ColorRGBA_{0.25f, 0.5f, 0.75f, 1.f});
}

TEST_F(CdrGolden, PointField) {
  sensor_msgs_msg_dds__PointField_ f{cstr("intensity"), 12, 7, 1};
  check(&sensor_msgs_msg_dds__PointField__desc, f);
}

TEST_F(CdrGolden, PointCloud2) {
  std::vector<sensor_msgs_msg_dds__PointField_> fields = {
      {cstr("x"), 0, 7, 1}, {cstr("y"), 4, 7, 1}, {cstr("z"), 8, 7, 1}, {cstr("ring"), 12, 4, 1}};
  std::vector<uint8_t> data(2 * 16);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<uint8_t>(3 * i + 1);
  sensor_msgs_msg_dds__PointCloud2_ c{};
  c.header_ = header("os_sensor");
  c.height_ = 1;
  c.width_ = 2;
  c.fields_ = seqOf<dds_sequence_sensor_msgs_msg_dds__PointField_>(fields);
  c.is_bigendian_ = false;
  c.point_step_ = 16;
  c.row_step_ = 32;
  c.data_ = seqOf<dds_sequence_uint8>(data);
  c.is_dense_ = true;
  check(&sensor_msgs_msg_dds__PointCloud2__desc, c);
}

geometry_msgs_msg_dds__TransformStamped_ transform(const char* parent, const char* child) {
  geometry_msgs_msg_dds__TransformStamped_ t{};
  t.header_ = header(parent);
  t.child_frame_id_ = cstr(child);
  t.transform_.translation_ = {0.5, 0.0, 1.25};
  t.transform_.rotation_ = {0.0, std::sqrt(0.5), 0.0, std::sqrt(0.5)};
  return t;
}

TEST_F(CdrGolden, TransformStamped) {
  check(&geometry_msgs_msg_dds__TransformStamped__desc, transform("odom", "base_link"));
}

TEST_F(CdrGolden, TFMessage) {
  std::vector<geometry_msgs_msg_dds__TransformStamped_> ts = {transform("map", "odom"),
                                                              transform("odom", "base_link_x")};
  tf2_msgs_msg_dds__TFMessage_ m{};
  m.transforms_ = seqOf<dds_sequence_geometry_msgs_msg_dds__TransformStamped_>(ts);
  check(&tf2_msgs_msg_dds__TFMessage__desc, m);
  std::vector<geometry_msgs_msg_dds__TransformStamped_> none;
  m.transforms_ = seqOf<dds_sequence_geometry_msgs_msg_dds__TransformStamped_>(none);
  check(&tf2_msgs_msg_dds__TFMessage__desc, m);
}

TEST_F(CdrGolden, PoseStamped) {
  geometry_msgs_msg_dds__PoseStamped_ p{};
  p.header_ = header("map");
  p.pose_ = pose();
  check(&geometry_msgs_msg_dds__PoseStamped__desc, p);
}

nav_msgs_msg_dds__MapMetaData_ metaData() {
  nav_msgs_msg_dds__MapMetaData_ m{};
  m.map_load_time_ = {100, 200};
  m.resolution_ = 0.05f;
  m.width_ = 3;
  m.height_ = 2;
  m.origin_ = pose();
  return m;
}

TEST_F(CdrGolden, MapMetaData) { check(&nav_msgs_msg_dds__MapMetaData__desc, metaData()); }

TEST_F(CdrGolden, OccupancyGrid) {
  std::vector<int8_t> data = {-1, 0, 37, 100, -1, 5};
  nav_msgs_msg_dds__OccupancyGrid_ g{};
  g.header_ = header("map");
  g.info_ = metaData();
  g.data_ = seqOf<dds_sequence_int8>(data);
  check(&nav_msgs_msg_dds__OccupancyGrid__desc, g);
}

visualization_msgs_msg_dds__Marker_ marker(std::vector<geometry_msgs_msg_dds__Point_>& points,
                                           std::vector<std_msgs_msg_dds__ColorRGBA_>& colors) {
  visualization_msgs_msg_dds__Marker_ m{};
  m.header_ = header("map");
  m.ns_ = cstr("octotrav_surface");
  m.id_ = 3;
  m.type_ = 6;
  m.action_ = 0;
  m.pose_ = pose();
  m.scale_ = {0.1, 0.1, 0.1};
  m.color_ = {0.f, 1.f, 0.f, 1.f};
  m.lifetime_ = {1, 500};
  m.frame_locked_ = true;
  m.points_ = seqOf<dds_sequence_geometry_msgs_msg_dds__Point_>(points);
  m.colors_ = seqOf<dds_sequence_std_msgs_msg_dds__ColorRGBA_>(colors);
  m.texture_resource_ = cstr("");
  m.texture_.header_ = header("");
  m.texture_.format_ = cstr("png");
  m.text_ = cstr("t");
  m.mesh_resource_ = cstr("");
  m.mesh_file_.filename_ = cstr("m.stl");
  m.mesh_use_embedded_materials_ = true;
  return m;
}

TEST_F(CdrGolden, Marker) {
  std::vector<geometry_msgs_msg_dds__Point_> points = {{0.05, 0.05, 0.05}, {0.15, -0.05, 0.05}};
  std::vector<std_msgs_msg_dds__ColorRGBA_> colors = {{0.f, 1.f, 0.f, 1.f}, {1.f, 0.f, 0.f, 1.f}};
  std::vector<visualization_msgs_msg_dds__UVCoordinate_> uv = {{0.5f, 0.25f}};
  std::vector<uint8_t> mesh = {1, 2, 3};
  visualization_msgs_msg_dds__Marker_ m = marker(points, colors);
  m.uv_coordinates_ = seqOf<dds_sequence_visualization_msgs_msg_dds__UVCoordinate_>(uv);
  m.mesh_file_.data_ = seqOf<dds_sequence_uint8>(mesh);
  check(&visualization_msgs_msg_dds__Marker__desc, m);
}

TEST_F(CdrGolden, MarkerArray) {
  std::vector<geometry_msgs_msg_dds__Point_> points = {{1.0, 2.0, 3.0}};
  std::vector<std_msgs_msg_dds__ColorRGBA_> colors = {{0.5f, 0.5f, 0.f, 1.f}};
  std::vector<geometry_msgs_msg_dds__Point_> no_points;
  std::vector<std_msgs_msg_dds__ColorRGBA_> no_colors;
  std::vector<visualization_msgs_msg_dds__Marker_> markers = {marker(points, colors),
                                                              marker(no_points, no_colors)};
  markers[1].id_ = 4;
  markers[1].action_ = 2;
  visualization_msgs_msg_dds__MarkerArray_ a{};
  a.markers_ = seqOf<dds_sequence_visualization_msgs_msg_dds__Marker_>(markers);
  check(&visualization_msgs_msg_dds__MarkerArray__desc, a);
}

// Our service: the 16-byte request header (client guid, sequence number) comes first, in the
// request and, echoed, in the reply.
TEST_F(CdrGolden, QueryPointsRequestAndResponse) {
  std::vector<geometry_msgs_msg_dds__Point_> points = {{0.5, 0.5, 0.0}, {-1.0, 2.0, 0.25}};
  octotrav_msgs_srv_dds__QueryPoints_Request_ req{};
  req.client_guid_ = 0x0102030405060708ull;
  req.sequence_number_ = 42;
  req.points_ = seqOf<dds_sequence_geometry_msgs_msg_dds__Point_>(points);
  const std::vector<uint8_t> req_bytes = encode(req);
  EXPECT_EQ(hex({req_bytes.begin(), req_bytes.begin() + 20}),
            "00 01 00 00 08 07 06 05 04 03 02 01 2a 00 00 00\n00 00 00 00");
  check(&octotrav_msgs_srv_dds__QueryPoints_Request__desc, req);

  std::vector<octotrav_msgs_msg_dds__Voxel_> voxels(2);
  voxels[0].found_ = true;
  voxels[0].key_[0] = 32768;
  voxels[0].key_[1] = 32769;
  voxels[0].key_[2] = 32767;
  voxels[0].center_ = {0.525, 0.525, -0.025};
  voxels[0].state_ = 0;
  voxels[0].t_ = 0.125f;
  voxels[0].sigma2_ = 0.01f;
  voxels[0].flags_ = 1;
  voxels[1].center_ = {-1.0, 2.0, 0.25};
  voxels[1].state_ = 2;
  voxels[1].t_ = 0.5f;
  voxels[1].sigma2_ = 2.0f;
  octotrav_msgs_srv_dds__QueryPoints_Response_ rsp{};
  rsp.client_guid_ = req.client_guid_;
  rsp.sequence_number_ = req.sequence_number_;
  rsp.status_ = 0;
  rsp.message_ = cstr("");
  rsp.revision_ = 9;
  rsp.voxels_ = seqOf<dds_sequence_octotrav_msgs_msg_dds__Voxel_>(voxels);
  const std::vector<uint8_t> rsp_bytes = encode(rsp);
  // The reply echoes the request's header (bytes 4..19).
  EXPECT_EQ(hex({rsp_bytes.begin() + 4, rsp_bytes.begin() + 20}),
            hex({req_bytes.begin() + 4, req_bytes.begin() + 20}));
  check(&octotrav_msgs_srv_dds__QueryPoints_Response__desc, rsp);
}

// Bytes that do not make a sample of the type are refused by Cyclone, not delivered.
TEST_F(CdrGolden, TruncatedBytesAreRefused) {
  RawTopic topic(participant_.get(), &nav_msgs_msg_dds__OccupancyGrid__desc,
                 "rt/octotrav_test/trunc");
  std::vector<int8_t> data = {1, 2, 3, 4};
  nav_msgs_msg_dds__OccupancyGrid_ g{};
  g.header_ = header("map");
  g.info_ = metaData();
  g.data_ = seqOf<dds_sequence_int8>(data);
  ASSERT_FALSE(topic.serialize(&g).empty());
  std::vector<uint8_t> bytes = encode(g);
  bytes.resize(bytes.size() - 3);  // the sequence claims 4 bytes, 1 is left
  EXPECT_FALSE(topic.writeRaw(bytes));
}

}  // namespace
}  // namespace octotrav::test
