#include "server/ros2/TransformBuffer.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>
#include <vector>

namespace octotrav::ros2 {
namespace {

constexpr std::size_t kMaxDepth = 64;  // longer parent chains are taken as a loop
constexpr double kStampEpsilon = 1e-9;

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

}  // namespace

std::string normalizeFrame(const std::string& frame) {
  std::size_t i = 0;
  while (i < frame.size() && frame[i] == '/') ++i;
  return frame.substr(i);
}

Status TransformBuffer::add(const std::string& parent_in, const std::string& child_in,
                            double stamp_s, const Rigid& T, bool is_static) {
  const std::string parent = normalizeFrame(parent_in), child = normalizeFrame(child_in);
  if (parent.empty() || child.empty()) {
    return Status::invalid("transform: empty frame name ('" + parent_in + "' -> '" + child_in +
                           "')");
  }
  if (parent == child) return Status::invalid("transform: frame '" + child + "' is its own parent");
  if (!std::isfinite(stamp_s)) return Status::invalid("transform " + child + ": stamp not finite");
  if (!T.t.allFinite() || !T.q.coeffs().allFinite()) {
    return Status::invalid("transform " + parent + " -> " + child + ": value not finite");
  }
  const double n = T.q.norm();
  if (std::abs(n - 1.0) > 1e-2) {
    return Status::invalid("transform " + parent + " -> " + child +
                           ": quaternion is not unit length (norm " + fmt(n) + ")");
  }
  auto it = edges_.find(child);
  if (it == edges_.end()) {
    if (edges_.size() >= max_frames_) {
      return Status::invalid("transform: more than " + std::to_string(max_frames_) + " frames");
    }
    it = edges_.emplace(child, Edge{}).first;
  }
  Edge& e = it->second;
  // A new parent, or a switch between static and dynamic, starts the edge afresh (as tf2 does
  // when a frame is re-parented).
  if (e.parent != parent || e.is_static != is_static) {
    e.parent = parent;
    e.is_static = is_static;
    e.samples.clear();
  }
  const Rigid value{T.t, T.q.normalized()};
  if (is_static) {
    e.samples.clear();
    e.samples.emplace(0.0, value);
    return Status::ok();
  }
  e.samples[stamp_s] = value;
  const double newest = e.samples.rbegin()->first;
  while (e.samples.size() > 2 && e.samples.begin()->first < newest - cache_s_) {
    e.samples.erase(e.samples.begin());
  }
  return Status::ok();
}

Result<Rigid> TransformBuffer::edgeAt(const std::string& child, const Edge& e,
                                      double stamp_s) const {
  if (e.is_static) return e.samples.begin()->second;
  const double oldest = e.samples.begin()->first, newest = e.samples.rbegin()->first;
  if (stamp_s < oldest - kStampEpsilon || stamp_s > newest + kStampEpsilon) {
    return Status::notFound("no transform " + e.parent + " -> " + child + " at " + fmt(stamp_s) +
                            " s (have " + fmt(oldest) + " .. " + fmt(newest) + " s)");
  }
  auto hi = e.samples.lower_bound(stamp_s);
  if (hi == e.samples.end()) return e.samples.rbegin()->second;  // within epsilon past newest
  if (hi->first <= stamp_s + kStampEpsilon || hi == e.samples.begin()) return hi->second;
  auto lo = std::prev(hi);
  const double s = (stamp_s - lo->first) / (hi->first - lo->first);
  return Rigid::interpolate(lo->second, hi->second, s);
}

Result<Rigid> TransformBuffer::lookup(const std::string& target_in, const std::string& source_in,
                                      double stamp_s) const {
  const std::string target = normalizeFrame(target_in), source = normalizeFrame(source_in);
  if (target == source) return Rigid{};
  // The chain of frames from f up to its root.
  auto chain = [&](const std::string& f) {
    std::vector<std::string> c{f};
    for (auto it = edges_.find(f); it != edges_.end() && c.size() <= kMaxDepth;
         it = edges_.find(it->second.parent)) {
      c.push_back(it->second.parent);
    }
    return c;
  };
  const std::vector<std::string> up_s = chain(source), up_t = chain(target);
  if (up_s.size() > kMaxDepth || up_t.size() > kMaxDepth) {
    return Status::invalid("transform: the parents of '" + source + "' or '" + target +
                           "' form a loop");
  }
  // The common ancestor: the first frame up from the source that is also up from the target.
  std::size_t is = up_s.size(), it = 0;
  for (std::size_t k = 0; k < up_s.size(); ++k) {
    const auto f = std::find(up_t.begin(), up_t.end(), up_s[k]);
    if (f != up_t.end()) {
      is = k;
      it = static_cast<std::size_t>(f - up_t.begin());
      break;
    }
  }
  const bool met = is < up_s.size();
  if (!met) {
    if (up_s.size() == 1) return Status::notFound("no transform has frame '" + source + "'");
    return Status::notFound("frames '" + source + "' (tree of '" + up_s.back() + "') and '" +
                            target + "' (tree of '" + up_t.back() + "') are not connected");
  }
  // T_ancestor_f for the part of each chain below the common ancestor.
  auto compose = [&](const std::vector<std::string>& c, std::size_t n) -> Result<Rigid> {
    Rigid T;
    for (std::size_t k = n; k-- > 0;) {
      const Edge& e = edges_.at(c[k]);
      auto r = edgeAt(c[k], e, stamp_s);
      if (!r) return r.status();
      T = T * r.value();
    }
    return T;
  };
  auto T_a_s = compose(up_s, is);
  if (!T_a_s) return T_a_s.status();
  auto T_a_t = compose(up_t, it);
  if (!T_a_t) return T_a_t.status();
  return T_a_t->inverse() * T_a_s.value();
}

}  // namespace octotrav::ros2
