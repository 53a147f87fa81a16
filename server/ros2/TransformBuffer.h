#pragma once

#include <cstddef>
#include <map>
#include <string>

#include "octree_trav/Status.h"
#include "server/ros2/Rigid.h"

namespace octotrav::ros2 {

/// A small tf2-like buffer: for each child frame its parent and the transforms T_parent_child
/// received on rt/tf (time-stamped, kept for cache_s) or rt/tf_static (valid at every time).
/// lookup() walks the tree from both frames to their common ancestor and interpolates every
/// edge at the asked time; it never extrapolates. Not thread-safe: one thread feeds and asks.
class TransformBuffer {
 public:
  explicit TransformBuffer(double cache_s = 10.0, std::size_t max_frames = 1000)
      : cache_s_(cache_s), max_frames_(max_frames) {}

  /// Adds one transform. Refused (buffer unchanged): empty or equal frame names, a stamp or
  /// value that is not finite, a quaternion far from unit length, too many frames.
  Status add(const std::string& parent, const std::string& child, double stamp_s,
             const Rigid& T_parent_child, bool is_static);

  /// T_target_source at stamp_s: maps points of `source` into `target`. Fails, saying why,
  /// when a frame is unknown, the frames are in different trees, or an edge has no transforms
  /// around stamp_s.
  Result<Rigid> lookup(const std::string& target, const std::string& source, double stamp_s) const;

  std::size_t frames() const { return edges_.size(); }

 private:
  struct Edge {
    std::string parent;
    bool is_static = false;
    std::map<double, Rigid> samples;  // stamp -> T_parent_child (one sample when static)
  };
  Result<Rigid> edgeAt(const std::string& child, const Edge& e, double stamp_s) const;

  double cache_s_;
  std::size_t max_frames_;
  std::map<std::string, Edge> edges_;  // child -> its edge to the parent
};

/// tf2 names frames without a leading slash; ROS 1 habits put one. "/base_link" -> "base_link".
std::string normalizeFrame(const std::string& frame);

}  // namespace octotrav::ros2
