#pragma once

#include <octomap/octomap_types.h>

#include <string>
#include <vector>

#include "octree_trav/Status.h"

namespace octotrav::cli {

/// The sensor pose x, y, z [m, map frame] and unit quaternion qw, qx, qy, qz from seven numbers
/// given as text. A quaternion whose norm is off 1 by more than 1e-3 is refused (it would skew
/// the scan); one within is normalised.
Result<octomap::pose6d> parseSensorPose(const std::vector<std::string>& fields);

/// Same from "x,y,z,qw,qx,qy,qz".
Result<octomap::pose6d> parseSensorPose(const std::string& comma_list);

}  // namespace octotrav::cli
