#pragma once

#include <cstddef>
#include <deque>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "octree_trav/Status.h"
#include "server/ros2/Rigid.h"

namespace octotrav::ros2 {

/// A decoded cloud waiting for the transform from the map frame to its frame at its stamp.
struct PendingCloud {
  std::string frame;       ///< header.frame_id of the cloud
  double stamp_s = 0;      ///< header.stamp [s]
  double arrived_s = 0;    ///< when it arrived [s, the caller's clock]
  std::vector<float> xyz;  ///< points in `frame`
};

/// Clouds wait here, in arrival order, until their transform is known or `wait_s` has passed
/// since they arrived: then they are refused, never inserted with a guessed pose.
class PendingClouds {
 public:
  using Lookup = std::function<Result<Rigid>(const std::string& frame, double stamp_s)>;
  using Ready = std::function<void(PendingCloud&&, const Rigid& T_map_cloud)>;
  using Expired = std::function<void(PendingCloud&&, const std::string& why)>;

  PendingClouds(double wait_s, std::size_t capacity) : wait_s_(wait_s), capacity_(capacity) {}

  /// Queues a cloud; when the queue is full the oldest one is given to `expired` first.
  void push(PendingCloud cloud, const Expired& expired);

  /// Hands every cloud whose transform is known to `ready`, in arrival order, and every cloud
  /// that waited longer than wait_s to `expired`. A cloud still waiting holds back the ones
  /// behind it, so that clouds reach the map in the order they came.
  void poll(double now_s, const Lookup& lookup, const Ready& ready, const Expired& expired);

  std::size_t size() const { return queue_.size(); }
  bool empty() const { return queue_.empty(); }

 private:
  double wait_s_;
  std::size_t capacity_;
  std::deque<PendingCloud> queue_;
};

}  // namespace octotrav::ros2
