#include "server/dds/Ros2Messages.h"

#include "server/dds/Conversions.h"

namespace octotrav::dds {
namespace {

char kEmpty[] = "";

}  // namespace

ros2::PointCloudIn toPointCloudIn(const sensor_msgs_msg_dds__PointCloud2_& c) {
  ros2::PointCloudIn in;
  in.height = c.height_;
  in.width = c.width_;
  in.is_bigendian = c.is_bigendian_;
  in.point_step = c.point_step_;
  in.row_step = c.row_step_;
  in.fields.reserve(c.fields_._length);
  for (uint32_t i = 0; i < c.fields_._length; ++i) {
    const auto& f = c.fields_._buffer[i];
    in.fields.push_back({f.name_ ? f.name_ : "", f.offset_, f.datatype_, f.count_});
  }
  in.data = c.data_._buffer;
  in.size = c.data_._length;
  return in;
}

ros2::Rigid toRigid(const geometry_msgs_msg_dds__Transform_& t) {
  ros2::Rigid r;
  r.t = {t.translation_.x_, t.translation_.y_, t.translation_.z_};
  r.q = Eigen::Quaterniond(t.rotation_.w_, t.rotation_.x_, t.rotation_.y_, t.rotation_.z_);
  return r;
}

ros2::Rigid toRigid(const geometry_msgs_msg_dds__Pose_& p) {
  ros2::Rigid r;
  r.t = {p.position_.x_, p.position_.y_, p.position_.z_};
  r.q = Eigen::Quaterniond(p.orientation_.w_, p.orientation_.x_, p.orientation_.y_,
                           p.orientation_.z_);
  return r;
}

void fillGrid(const ros2::OccupancyGridOut& g, const std::string& frame,
              const builtin_interfaces_msg_dds__Time_& stamp, GridSample& out) {
  out.frame = frame;
  auto& m = out.msg;
  m = nav_msgs_msg_dds__OccupancyGrid_{};
  m.header_.stamp_ = stamp;
  m.header_.frame_id_ = borrow(out.frame);
  m.info_.map_load_time_ = stamp;
  m.info_.resolution_ = g.resolution;
  m.info_.width_ = g.width;
  m.info_.height_ = g.height;
  m.info_.origin_.position_ = {g.origin_x, g.origin_y, g.origin_z};
  m.info_.origin_.orientation_ = {0, 0, 0, 1};
  m.data_._buffer = g.data->empty() ? nullptr : const_cast<int8_t*>(g.data->data());
  m.data_._length = m.data_._maximum = static_cast<uint32_t>(g.data->size());
  m.data_._release = false;
}

namespace {

void fillCubeList(const ros2::CubeList& c, visualization_msgs_msg_dds__Marker_& m,
                  std::vector<geometry_msgs_msg_dds__Point_>& points,
                  std::vector<std_msgs_msg_dds__ColorRGBA_>& colors) {
  m.id_ = c.id;
  m.type_ = ros2::kMarkerCubeList;
  m.action_ = c.points.empty() ? ros2::kMarkerDelete : ros2::kMarkerAdd;
  m.pose_.orientation_.w_ = 1.0;
  m.scale_ = {c.scale[0], c.scale[1], c.scale[2]};
  m.color_ = {1.f, 1.f, 1.f, 1.f};  // unused: every point has its colour
  points.resize(c.points.size());
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    points[i] = {c.points[i][0], c.points[i][1], c.points[i][2]};
  }
  colors.resize(c.colors.size());
  for (std::size_t i = 0; i < c.colors.size(); ++i) {
    colors[i] = {c.colors[i].r, c.colors[i].g, c.colors[i].b, c.colors[i].a};
  }
  borrow(m.points_, points);
  borrow(m.colors_, colors);
  // Every string member gets a string: the serializer is not handed null pointers.
  m.texture_resource_ = kEmpty;
  m.texture_.header_.frame_id_ = kEmpty;
  m.texture_.format_ = kEmpty;
  m.text_ = kEmpty;
  m.mesh_resource_ = kEmpty;
  m.mesh_file_.filename_ = kEmpty;
}

}  // namespace

void fillMarkers(const ros2::SurfaceMarkers& s, const std::string& frame,
                 const builtin_interfaces_msg_dds__Time_& stamp, MarkerArraySample& out) {
  out.frame = frame;
  const ros2::CubeList* lists[2] = {&s.surface, &s.touched};
  out.markers.assign(2, visualization_msgs_msg_dds__Marker_{});
  out.ns.assign(2, std::string());
  out.points.assign(2, {});
  out.colors.assign(2, {});
  for (int i = 0; i < 2; ++i) {
    auto& m = out.markers[i];
    out.ns[i] = lists[i]->ns;
    m.header_.stamp_ = stamp;
    m.header_.frame_id_ = borrow(out.frame);
    m.ns_ = borrow(out.ns[i]);
    fillCubeList(*lists[i], m, out.points[i], out.colors[i]);
  }
  borrow(out.msg.markers_, out.markers);
}

}  // namespace octotrav::dds
