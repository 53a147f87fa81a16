#pragma once

// The CDR encoding of each ROS 2 standard type and of QueryPoints, field by field in the order
// of the ROS 2 definitions, written with CdrWriter (not with Cyclone DDS).

#include "OctoTravSrvs.h"
#include "Ros2Std.h"
#include "support/CdrWriter.h"

namespace octotrav::test {

inline void put(CdrWriter& w, const builtin_interfaces_msg_dds__Time_& v) {
  w.i32(v.sec_);
  w.u32(v.nanosec_);
}
inline void put(CdrWriter& w, const builtin_interfaces_msg_dds__Duration_& v) {
  w.i32(v.sec_);
  w.u32(v.nanosec_);
}
inline void put(CdrWriter& w, const std_msgs_msg_dds__Header_& v) {
  put(w, v.stamp_);
  w.str(v.frame_id_);
}
inline void put(CdrWriter& w, const std_msgs_msg_dds__ColorRGBA_& v) {
  w.f32(v.r_);
  w.f32(v.g_);
  w.f32(v.b_);
  w.f32(v.a_);
}
inline void put(CdrWriter& w, const geometry_msgs_msg_dds__Point_& v) {
  w.f64(v.x_);
  w.f64(v.y_);
  w.f64(v.z_);
}
inline void put(CdrWriter& w, const geometry_msgs_msg_dds__Vector3_& v) {
  w.f64(v.x_);
  w.f64(v.y_);
  w.f64(v.z_);
}
inline void put(CdrWriter& w, const geometry_msgs_msg_dds__Quaternion_& v) {
  w.f64(v.x_);
  w.f64(v.y_);
  w.f64(v.z_);
  w.f64(v.w_);
}
inline void put(CdrWriter& w, const geometry_msgs_msg_dds__Pose_& v) {
  put(w, v.position_);
  put(w, v.orientation_);
}
inline void put(CdrWriter& w, const geometry_msgs_msg_dds__PoseStamped_& v) {
  put(w, v.header_);
  put(w, v.pose_);
}
inline void put(CdrWriter& w, const geometry_msgs_msg_dds__Transform_& v) {
  put(w, v.translation_);
  put(w, v.rotation_);
}
inline void put(CdrWriter& w, const geometry_msgs_msg_dds__TransformStamped_& v) {
  put(w, v.header_);
  w.str(v.child_frame_id_);
  put(w, v.transform_);
}

template <typename Seq>
void putSeq(CdrWriter& w, const Seq& s) {
  w.count(s._length);
  for (uint32_t i = 0; i < s._length; ++i) put(w, s._buffer[i]);
}
template <typename Seq>
void putBytes(CdrWriter& w, const Seq& s) {
  w.count(s._length);
  for (uint32_t i = 0; i < s._length; ++i) w.u8(static_cast<uint8_t>(s._buffer[i]));
}

inline void put(CdrWriter& w, const tf2_msgs_msg_dds__TFMessage_& v) { putSeq(w, v.transforms_); }
inline void put(CdrWriter& w, const sensor_msgs_msg_dds__PointField_& v) {
  w.str(v.name_);
  w.u32(v.offset_);
  w.u8(v.datatype_);
  w.u32(v.count_);
}
inline void put(CdrWriter& w, const sensor_msgs_msg_dds__PointCloud2_& v) {
  put(w, v.header_);
  w.u32(v.height_);
  w.u32(v.width_);
  putSeq(w, v.fields_);
  w.boolean(v.is_bigendian_);
  w.u32(v.point_step_);
  w.u32(v.row_step_);
  putBytes(w, v.data_);
  w.boolean(v.is_dense_);
}
inline void put(CdrWriter& w, const sensor_msgs_msg_dds__CompressedImage_& v) {
  put(w, v.header_);
  w.str(v.format_);
  putBytes(w, v.data_);
}
inline void put(CdrWriter& w, const nav_msgs_msg_dds__MapMetaData_& v) {
  put(w, v.map_load_time_);
  w.f32(v.resolution_);
  w.u32(v.width_);
  w.u32(v.height_);
  put(w, v.origin_);
}
inline void put(CdrWriter& w, const nav_msgs_msg_dds__OccupancyGrid_& v) {
  put(w, v.header_);
  put(w, v.info_);
  putBytes(w, v.data_);
}
inline void put(CdrWriter& w, const visualization_msgs_msg_dds__UVCoordinate_& v) {
  w.f32(v.u_);
  w.f32(v.v_);
}
inline void put(CdrWriter& w, const visualization_msgs_msg_dds__MeshFile_& v) {
  w.str(v.filename_);
  putBytes(w, v.data_);
}
inline void put(CdrWriter& w, const visualization_msgs_msg_dds__Marker_& v) {
  put(w, v.header_);
  w.str(v.ns_);
  w.i32(v.id_);
  w.i32(v.type_);
  w.i32(v.action_);
  put(w, v.pose_);
  put(w, v.scale_);
  put(w, v.color_);
  put(w, v.lifetime_);
  w.boolean(v.frame_locked_);
  putSeq(w, v.points_);
  putSeq(w, v.colors_);
  w.str(v.texture_resource_);
  put(w, v.texture_);
  putSeq(w, v.uv_coordinates_);
  w.str(v.text_);
  w.str(v.mesh_resource_);
  put(w, v.mesh_file_);
  w.boolean(v.mesh_use_embedded_materials_);
}
inline void put(CdrWriter& w, const visualization_msgs_msg_dds__MarkerArray_& v) {
  putSeq(w, v.markers_);
}

// --- one of our services: the 16-byte request header, then the fields ------------------------
inline void put(CdrWriter& w, const octotrav_msgs_msg_dds__Voxel_& v) {
  w.boolean(v.found_);
  for (uint16_t k : v.key_) w.u16(k);
  put(w, v.center_);
  w.i8(v.state_);
  w.f32(v.t_);
  w.f32(v.sigma2_);
  w.u8(v.flags_);
}
inline void put(CdrWriter& w, const octotrav_msgs_srv_dds__QueryPoints_Request_& v) {
  w.u64(v.client_guid_);
  w.i64(v.sequence_number_);
  putSeq(w, v.points_);
}
inline void put(CdrWriter& w, const octotrav_msgs_srv_dds__QueryPoints_Response_& v) {
  w.u64(v.client_guid_);
  w.i64(v.sequence_number_);
  w.i32(v.status_);
  w.str(v.message_);
  w.u64(v.revision_);
  putSeq(w, v.voxels_);
}

template <typename T>
std::vector<uint8_t> encode(const T& v) {
  CdrWriter w;
  put(w, v);
  return w.bytes();
}

}  // namespace octotrav::test
