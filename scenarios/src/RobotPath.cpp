#include "scenarios/RobotPath.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace octotrav::scenarios {

namespace {
double segmentDistance(double px, double py, const Waypoint& a, const Waypoint& b, double u_max) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double l2 = dx * dx + dy * dy;
  double u = l2 > 0 ? ((px - a.x) * dx + (py - a.y) * dy) / l2 : 0.0;
  u = std::clamp(u, 0.0, u_max);
  return std::hypot(px - (a.x + u * dx), py - (a.y + u * dy));
}
}  // namespace

RobotPath::RobotPath(std::vector<Waypoint> waypoints) : waypoints_(std::move(waypoints)) {
  times_.push_back(0.0);
  for (std::size_t i = 1; i < waypoints_.size(); ++i) {
    const Waypoint& a = waypoints_[i - 1];
    const Waypoint& b = waypoints_[i];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    times_.push_back(times_.back() + len / a.speed_mps);
  }
}

double RobotPath::length() const {
  double l = 0;
  for (std::size_t i = 1; i < waypoints_.size(); ++i) {
    l += std::hypot(waypoints_[i].x - waypoints_[i - 1].x, waypoints_[i].y - waypoints_[i - 1].y);
  }
  return l;
}

PathSample RobotPath::at(double time_s) const {
  PathSample s;
  if (waypoints_.empty()) return s;
  if (waypoints_.size() == 1) {
    s.x = waypoints_[0].x;
    s.y = waypoints_[0].y;
    s.z_hint = waypoints_[0].z;
    return s;
  }
  std::size_t i = 1;
  while (i + 1 < times_.size() && times_[i] < time_s) ++i;
  const Waypoint& a = waypoints_[i - 1];
  const Waypoint& b = waypoints_[i];
  const double span = times_[i] - times_[i - 1];
  const double u = span > 0 ? std::clamp((time_s - times_[i - 1]) / span, 0.0, 1.0) : 1.0;
  s.x = a.x + u * (b.x - a.x);
  s.y = a.y + u * (b.y - a.y);
  s.z_hint = a.z + u * (b.z - a.z);
  s.yaw_rad = std::atan2(b.y - a.y, b.x - a.x);
  return s;
}

double RobotPath::distanceTo(double x, double y) const {
  return distanceTo(x, y, std::numeric_limits<double>::infinity());
}

double RobotPath::distanceTo(double x, double y, double until_s) const {
  if (waypoints_.empty()) return std::numeric_limits<double>::infinity();
  double best = std::hypot(x - waypoints_[0].x, y - waypoints_[0].y);
  for (std::size_t i = 1; i < waypoints_.size(); ++i) {
    if (times_[i - 1] > until_s) break;
    const double span = times_[i] - times_[i - 1];
    const double u_max = span > 0 ? std::min(1.0, (until_s - times_[i - 1]) / span) : 1.0;
    best = std::min(best, segmentDistance(x, y, waypoints_[i - 1], waypoints_[i], u_max));
  }
  return best;
}

}  // namespace octotrav::scenarios
