#include "octree_trav/query/PathCost.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "octree_trav/TraversabilityMap.h"
#include "octree_trav/VoxelFlags.h"

namespace octotrav {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) +
                   (b[2] - a[2]) * (b[2] - a[2]));
}

std::string describe(const std::array<double, 3>& p) {
  std::ostringstream s;
  s << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return s.str();
}

// The messages name the operation as the wire and the documents do: path_cost.
Status checkVertex(const TraversabilityMap& map, const std::array<double, 3>& p, std::size_t i) {
  const std::string what = "path_cost: vertex " + std::to_string(i) + ": point " + describe(p);
  if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
    return Status::invalid(what + " is not finite");
  }
  octomap::OcTreeKey key;
  if (!map.tree().coordToKeyChecked(p[0], p[1], p[2], key)) {
    return Status::outOfRange(what + " is outside the octree's range");
  }
  return Status::ok();
}

}  // namespace

Result<PathCost> pathCost(const TraversabilityMap& map,
                          const std::vector<std::array<double, 3>>& polyline) {
  if (polyline.empty()) return Status::invalid("path_cost: the polyline has no points");
  for (std::size_t i = 0; i < polyline.size(); ++i) {
    if (Status s = checkVertex(map, polyline[i], i); !s.isOk()) return s;
  }
  const double res = map.resolution();
  double total = 0;
  for (std::size_t i = 1; i < polyline.size(); ++i) total += distance(polyline[i - 1], polyline[i]);
  if (total / res > kMaxPathSamples) {
    std::ostringstream s;
    s << "path_cost: the polyline is " << total << " m long, too long to sample at " << res << " m";
    return Status::invalid(s.str());
  }
  PathCost out;
  out.max_t = kNaN;
  out.first_blocked = {kNaN, kNaN, kNaN};
  out.length = total;
  std::size_t touched = 0;
  auto sample = [&](double x, double y, double z, double step) {
    const VoxelAnswer v = map.query(x, y, z);
    ++out.samples;
    const bool known = v.found && v.state != TravState::kUnknown && std::isfinite(v.t);
    if (known) out.max_t = std::isnan(out.max_t) ? v.t : std::max<double>(out.max_t, v.t);
    // Unknown ground costs as much as an obstacle: a planner should not prefer it.
    out.cost += (known ? v.t : 1.0) * step;
    if (v.flags & kFlagTouched) ++touched;
    if (v.state != TravState::kTraversable && !out.blocked) {
      out.blocked = true;
      out.first_blocked = {x, y, z};
    }
  };
  const auto& p0 = polyline.front();
  sample(p0[0], p0[1], p0[2], 0.0);
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    const auto& a = polyline[i - 1];
    const auto& b = polyline[i];
    const double len = distance(a, b);
    const std::size_t n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(len / res)));
    for (std::size_t k = 1; k <= n; ++k) {
      const double f = static_cast<double>(k) / static_cast<double>(n);
      sample(a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]),
             len / static_cast<double>(n));
    }
  }
  out.touched_share = static_cast<double>(touched) / static_cast<double>(out.samples);
  return out;
}

}  // namespace octotrav
