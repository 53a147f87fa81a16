#include "scenarios/SolidBvh.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace octotrav::scenarios {

namespace {
constexpr int kLeafSize = 4;
constexpr double kTouch = 1e-9;  // intervals closer than this are one solid
}  // namespace

SolidBvh::SolidBvh(std::vector<std::unique_ptr<Solid>> solids) : solids_(std::move(solids)) {
  for (const auto& s : solids_) solid_boxes_.push_back(s->bounds());
  order_.resize(solids_.size());
  for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<int>(i);
  if (!solids_.empty()) {
    nodes_.reserve(2 * solids_.size());
    build(0, static_cast<int>(solids_.size()), 0);
  }
}

int SolidBvh::build(int first, int count, int depth) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Aabb box, centres;
  for (int i = first; i < first + count; ++i) {
    box.extend(solid_boxes_[order_[i]]);
    centres.extend(solid_boxes_[order_[i]].centre());
  }
  nodes_[id].box = box;
  if (count <= kLeafSize || depth > 40) {
    nodes_[id].first = first;
    nodes_[id].count = count;
    return id;
  }
  int axis = 0;
  const Eigen::Vector3d ext = centres.hi - centres.lo;
  if (ext.y() > ext[axis]) axis = 1;
  if (ext.z() > ext[axis]) axis = 2;
  const int mid = first + count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + first + count,
                   [&](int a, int b) {
                     return solid_boxes_[a].centre()[axis] < solid_boxes_[b].centre()[axis];
                   });
  const int left = build(first, mid - first, depth + 1);
  const int right = build(mid, first + count - mid, depth + 1);
  nodes_[id].left = left;
  nodes_[id].right = right;
  return id;
}

bool SolidBvh::castRay(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max,
                       double& t_hit) const {
  if (nodes_.empty()) return false;
  const double inf = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d inv(d.x() != 0 ? 1.0 / d.x() : inf, d.y() != 0 ? 1.0 / d.y() : inf,
                            d.z() != 0 ? 1.0 / d.z() : inf);
  double best = t_max;
  bool hit = false;
  // Stack of (node, entry distance); the nearer child is visited first so that the best hit
  // shrinks early and prunes the farther subtrees.
  std::pair<int, double> stack[128];
  int top = 0;
  double t_root;
  if (!nodes_[0].box.rayEntry(o, inv, best, t_root)) return false;
  stack[top++] = {0, t_root};
  while (top > 0) {
    const auto [id, t_entry] = stack[--top];
    if (t_entry > best) continue;
    const Node& n = nodes_[id];
    if (n.left < 0) {
      for (int i = n.first; i < n.first + n.count; ++i) {
        double t;
        if (solids_[order_[i]]->intersectRay(o, d, best, t) && t < best) {
          best = t;
          hit = true;
        }
      }
      continue;
    }
    double tl, tr;
    const bool hl = nodes_[n.left].box.rayEntry(o, inv, best, tl);
    const bool hr = nodes_[n.right].box.rayEntry(o, inv, best, tr);
    if (hl && hr) {
      if (tl <= tr) {
        stack[top++] = {n.right, tr};
        stack[top++] = {n.left, tl};
      } else {
        stack[top++] = {n.left, tl};
        stack[top++] = {n.right, tr};
      }
    } else if (hl) {
      stack[top++] = {n.left, tl};
    } else if (hr) {
      stack[top++] = {n.right, tr};
    }
  }
  if (hit) t_hit = best;
  return hit;
}

std::vector<Eigen::Vector2d> SolidBvh::columnIntervals(double x, double y) const {
  std::vector<Eigen::Vector2d> out;
  for (const ColumnSpan& s : columnSpans(x, y)) out.emplace_back(s.lo, s.hi);
  return out;
}

std::vector<ColumnSpan> SolidBvh::columnSpans(double x, double y) const {
  std::vector<ColumnSpan> iv;
  if (nodes_.empty()) return iv;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (!n.box.containsXY(x, y)) continue;
    if (n.left < 0) {
      for (int i = n.first; i < n.first + n.count; ++i) {
        double lo, hi;
        if (solids_[order_[i]]->columnInterval(x, y, lo, hi)) iv.push_back({lo, hi, order_[i]});
      }
    } else {
      stack[top++] = n.left;
      stack[top++] = n.right;
    }
  }
  // Sorted by bottom, ties by solid index, so that the result does not depend on the tree.
  std::sort(iv.begin(), iv.end(), [](const ColumnSpan& a, const ColumnSpan& b) {
    return a.lo != b.lo ? a.lo < b.lo : a.top_solid < b.top_solid;
  });
  std::vector<ColumnSpan> merged;
  for (const ColumnSpan& v : iv) {
    if (!merged.empty() && v.lo <= merged.back().hi + kTouch) {
      ColumnSpan& m = merged.back();
      if (v.hi > m.hi + kTouch) {
        m.top_solid = v.top_solid;
      } else if (v.hi >= m.hi - kTouch && v.top_solid < m.top_solid) {
        m.top_solid = v.top_solid;  // two tops at one height: the first solid names it
      }
      m.hi = std::max(m.hi, v.hi);
    } else {
      merged.push_back(v);
    }
  }
  return merged;
}

}  // namespace octotrav::scenarios
