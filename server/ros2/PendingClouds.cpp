#include "server/ros2/PendingClouds.h"

namespace octotrav::ros2 {

void PendingClouds::push(PendingCloud cloud, const Expired& expired) {
  while (capacity_ > 0 && queue_.size() >= capacity_) {
    PendingCloud old = std::move(queue_.front());
    queue_.pop_front();
    expired(std::move(old), "more than " + std::to_string(capacity_) +
                                " clouds waiting for their transform; the oldest is dropped");
  }
  queue_.push_back(std::move(cloud));
}

void PendingClouds::poll(double now_s, const Lookup& lookup, const Ready& ready,
                         const Expired& expired) {
  while (!queue_.empty()) {
    PendingCloud& head = queue_.front();
    auto T = lookup(head.frame, head.stamp_s);
    if (T) {
      PendingCloud c = std::move(head);
      queue_.pop_front();
      ready(std::move(c), T.value());
      continue;
    }
    if (now_s - head.arrived_s < wait_s_) return;
    PendingCloud c = std::move(head);
    queue_.pop_front();
    expired(std::move(c), T.status().message());
  }
}

}  // namespace octotrav::ros2
