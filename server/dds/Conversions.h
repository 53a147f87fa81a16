#pragma once

#include <string>
#include <vector>

#include "OctoTravMsgs.h"
#include "OctoTravSrvs.h"
#include "octotrav_wire/Borrow.h"
#include "server/service/MapServiceTypes.h"

namespace octotrav::dds {

/// IDL samples <-> the service's plain types. The only place that knows both sides. Outgoing
/// samples borrow the memory of the vectors and strings they are filled from (Borrow.h): keep
/// those alive until the sample has been written.

double toSeconds(const builtin_interfaces_msg_dds__Time_& t);
builtin_interfaces_msg_dds__Time_ nowStamp();

server::PoseIn toPose(const geometry_msgs_msg_dds__Pose_& p);
server::ScanIn toScan(const octotrav_msgs_msg_dds__Scan_& s);
server::PoseStampedIn toPoseStamped(const geometry_msgs_msg_dds__PoseStamped_& p);
server::FlippersIn toFlippers(const octotrav_msgs_msg_dds__FlipperState_& f);
server::TactileIn toTactile(const octotrav_msgs_msg_dds__TactileFrame_& f);

std::vector<std::array<double, 3>> toPoints(const dds_sequence_geometry_msgs_msg_dds__Point_& seq);

octotrav_msgs_msg_dds__Voxel_ toVoxel(const VoxelAnswer& a);
std::vector<octotrav_msgs_msg_dds__Voxel_> toVoxels(const std::vector<VoxelAnswer>& answers);

/// The status sample and the storage its sequences and strings point into.
struct StatusSample {
  octotrav_msgs_msg_dds__Status_ msg{};
  std::vector<std::string> reasons;
  std::vector<octotrav_msgs_msg_dds__RefusedCount_> refused;
  std::string last_error;
  std::string frame_id;
};
void fillStatus(const server::ServiceStats& s, const std::string& frame_id, StatusSample& out);

}  // namespace octotrav::dds
