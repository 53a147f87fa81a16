#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "scenarios/Aabb.h"
#include "scenarios/Solid.h"

namespace octotrav::scenarios {

/// One interval of the union of the solids along a vertical line, and which solid its top
/// belongs to (an index into the list the hierarchy was built from).
struct ColumnSpan {
  double lo = 0, hi = 0;
  int top_solid = -1;
};

/// A bounding volume hierarchy over a scene's solids (median split on the longest axis), so
/// that a 28,800-ray scan against a rubble field takes milliseconds, and vertical column
/// queries for the ground truth touch only the solids above a point.
class SolidBvh {
 public:
  explicit SolidBvh(std::vector<std::unique_ptr<Solid>> solids);

  /// Nearest hit of the ray o + t d (d unit) within (0, t_max]; false when nothing is hit.
  bool castRay(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max,
               double& t_hit) const;
  /// The union of all solids along the vertical line through (x, y), as sorted disjoint
  /// intervals [lo, hi] (touching ones merged).
  std::vector<Eigen::Vector2d> columnIntervals(double x, double y) const;
  /// The same intervals, each with the solid whose top is the interval's top (the first in
  /// build order where several end at the same height).
  std::vector<ColumnSpan> columnSpans(double x, double y) const;

  const Aabb& bounds() const { return nodes_.empty() ? empty_ : nodes_[0].box; }
  std::size_t solidCount() const { return solids_.size(); }

 private:
  struct Node {
    Aabb box;
    int left = -1, right = -1;  // children; -1 for a leaf
    int first = 0, count = 0;   // leaf range into order_
  };
  int build(int first, int count, int depth);

  std::vector<std::unique_ptr<Solid>> solids_;
  std::vector<Aabb> solid_boxes_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
  Aabb empty_;
};

}  // namespace octotrav::scenarios
