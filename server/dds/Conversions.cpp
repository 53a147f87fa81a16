#include "server/dds/Conversions.h"

#include <chrono>
#include <cmath>

namespace octotrav::dds {

double toSeconds(const builtin_interfaces_msg_dds__Time_& t) {
  return static_cast<double>(t.sec_) + 1e-9 * static_cast<double>(t.nanosec_);
}

builtin_interfaces_msg_dds__Time_ nowStamp() {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                      std::chrono::system_clock::now().time_since_epoch())
                      .count();
  builtin_interfaces_msg_dds__Time_ t;
  t.sec_ = static_cast<int32_t>(ns / 1000000000);
  t.nanosec_ = static_cast<uint32_t>(ns % 1000000000);
  return t;
}

server::PoseIn toPose(const geometry_msgs_msg_dds__Pose_& p) {
  server::PoseIn out;
  out.x = p.position_.x_;
  out.y = p.position_.y_;
  out.z = p.position_.z_;
  out.qw = p.orientation_.w_;
  out.qx = p.orientation_.x_;
  out.qy = p.orientation_.y_;
  out.qz = p.orientation_.z_;
  return out;
}

server::ScanIn toScan(const octotrav_msgs_msg_dds__Scan_& s) {
  server::ScanIn out;
  out.stamp_s = toSeconds(s.header_.stamp_);
  out.sensor_pose = toPose(s.sensor_pose_);
  out.xyz.assign(s.points_._buffer, s.points_._buffer + s.points_._length);
  return out;
}

server::PoseStampedIn toPoseStamped(const geometry_msgs_msg_dds__PoseStamped_& p) {
  server::PoseStampedIn out;
  out.stamp_s = toSeconds(p.header_.stamp_);
  out.pose = toPose(p.pose_);
  return out;
}

server::FlippersIn toFlippers(const octotrav_msgs_msg_dds__FlipperState_& f) {
  server::FlippersIn out;
  out.stamp_s = toSeconds(f.header_.stamp_);
  for (std::size_t i = 0; i < out.angles_rad.size(); ++i) out.angles_rad[i] = f.angles_rad_[i];
  return out;
}

server::TactileIn toTactile(const octotrav_msgs_msg_dds__TactileFrame_& f) {
  server::TactileIn out;
  out.stamp_s = toSeconds(f.header_.stamp_);
  out.module_id = f.module_id_ ? f.module_id_ : "";
  out.rows = f.rows_;
  out.cols = f.cols_;
  out.raw.assign(f.raw_._buffer, f.raw_._buffer + f.raw_._length);
  return out;
}

std::vector<std::array<double, 3>> toPoints(const dds_sequence_geometry_msgs_msg_dds__Point_& seq) {
  std::vector<std::array<double, 3>> out(seq._length);
  for (uint32_t i = 0; i < seq._length; ++i) {
    out[i] = {seq._buffer[i].x_, seq._buffer[i].y_, seq._buffer[i].z_};
  }
  return out;
}

octotrav_msgs_msg_dds__Voxel_ toVoxel(const VoxelAnswer& a) {
  octotrav_msgs_msg_dds__Voxel_ v{};
  v.found_ = a.found;
  for (int i = 0; i < 3; ++i) v.key_[i] = a.found ? a.key[i] : 0;
  v.center_.x_ = a.x;
  v.center_.y_ = a.y;
  v.center_.z_ = a.z;
  v.state_ = static_cast<int8_t>(a.state);
  v.t_ = a.t;
  v.sigma2_ = a.sigma2;
  // Only the public flag goes on the wire; the others describe the core's bookkeeping.
  v.flags_ = static_cast<uint8_t>(a.flags & kFlagTouched);
  return v;
}

std::vector<octotrav_msgs_msg_dds__Voxel_> toVoxels(const std::vector<VoxelAnswer>& answers) {
  std::vector<octotrav_msgs_msg_dds__Voxel_> out;
  out.reserve(answers.size());
  for (const auto& a : answers) out.push_back(toVoxel(a));
  return out;
}

void fillStatus(const server::ServiceStats& s, const std::string& frame_id, StatusSample& out) {
  out.frame_id = frame_id;
  out.last_error = s.last_error;
  out.reasons.clear();
  out.refused.clear();
  out.reasons.reserve(s.refused.size());
  for (const auto& [reason, count] : s.refused) {
    out.reasons.push_back(reason);
    octotrav_msgs_msg_dds__RefusedCount_ r{};
    r.count_ = count;
    out.refused.push_back(r);
  }
  for (std::size_t i = 0; i < out.refused.size(); ++i)
    out.refused[i].reason_ = borrow(out.reasons[i]);
  auto& m = out.msg;
  m = octotrav_msgs_msg_dds__Status_{};
  m.header_.stamp_ = nowStamp();
  m.header_.frame_id_ = borrow(out.frame_id);
  m.revision_ = s.revision;
  m.resolution_ = s.resolution;
  m.bounds_min_ = {s.counts.min[0], s.counts.min[1], s.counts.min[2]};
  m.bounds_max_ = {s.counts.max[0], s.counts.max[1], s.counts.max[2]};
  m.leaf_nodes_ = s.counts.leaf_nodes;
  m.occupied_voxels_ = s.counts.occupied_voxels;
  m.free_voxels_ = s.counts.free_voxels;
  m.surface_voxels_ = s.counts.surface_voxels;
  m.traversable_ = s.counts.traversable;
  m.non_traversable_ = s.counts.non_traversable;
  m.unknown_surface_ = s.counts.unknown_surface;
  m.touched_ = s.counts.touched;
  m.scans_ = s.scans;
  m.poses_ = s.poses;
  m.flipper_states_ = s.flipper_states;
  m.tactile_frames_ = s.tactile_frames;
  m.scan_rate_hz_ = s.scan_rate_hz;
  m.pose_rate_hz_ = s.pose_rate_hz;
  m.flipper_rate_hz_ = s.flipper_rate_hz;
  m.tactile_rate_hz_ = s.tactile_rate_hz;
  borrow(m.refused_, out.refused);
  m.last_error_ = borrow(out.last_error);
}

}  // namespace octotrav::dds
