#pragma once

#include <string>
#include <vector>

#include "octree_trav/Status.h"
#include "tactile_layer/FlipperBuffer.h"
#include "tactile_layer/PoseBuffer.h"
#include "tactile_layer/TactileFrame.h"

namespace octotrav::tactile {

/// Readers of the recorded tactile, flipper and base-pose files (docs/tactile.md, "Records").
///
///  tactile.csv     `stamp,module,rows,cols,values`: one module frame a line, `values` the
///                  rows x cols raw values row-major, separated by spaces. Lines are grouped into
///                  robot frames in order: a frame ends where a module appears a second time.
///  flippers.csv    `stamp,fl,fr,bl,br`: flipper angles [deg].
///  base_poses.csv  `stamp,x,y,z,qw,qx,qy,qz`: the base pose T_W_B in the map frame.
///
/// A line that cannot be read (missing cell, not a number) fails the whole file with a message
/// naming the file and line. A frame whose size or values are wrong is read as it is: the
/// FrameValidator refuses it later and counts it.
class TactileRecords {
 public:
  static Result<std::vector<RobotFrame>> readTactile(const std::string& path);
  static Result<std::vector<RobotFrame>> parseTactile(const std::string& text,
                                                      const std::string& name);
  static Status readFlippers(const std::string& path, FlipperBuffer& out);
  static Status readBasePoses(const std::string& path, PoseBuffer& out);

  /// Writes frames in the tactile.csv format (atomically).
  static Status writeTactile(const std::string& path, const std::vector<RobotFrame>& frames);
};

}  // namespace octotrav::tactile
