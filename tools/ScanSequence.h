#pragma once

#include <octomap/octomap_types.h>

#include <string>
#include <vector>

#include "octree_trav/Status.h"

namespace octotrav::cli {

/// One row of a scan sequence folder's poses.csv.
struct SequenceEntry {
  std::string path;       ///< the PCD file, folder joined with the row's file name
  std::string where;      ///< "<folder>/poses.csv:<line>" for messages
  double stamp_s = 0.0;   ///< time of the scan [s]
  octomap::pose6d T_W_S;  ///< sensor pose in the map frame
  Status problem;         ///< not ok when the row could not be used (bad number, quaternion)
};

/// The header poses.csv must start with (docs/design.md section 5).
constexpr const char* kPosesHeader = "file,stamp,x,y,z,qw,qx,qy,qz";

/// Reads <folder>/poses.csv. A missing file or a wrong header fails the whole read; a bad row is
/// returned with its `problem` set (file and line in the message) so that the caller decides
/// whether to skip it.
Result<std::vector<SequenceEntry>> readScanSequence(const std::string& folder);

}  // namespace octotrav::cli
