#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "server/ros2/Ros2Options.h"
#include "server/service/MapService.h"

namespace octotrav::dds {

/// The DDS side of octotrav-server: one participant, the input readers, the update and status
/// writers and the service endpoints (docs/design.md section 4), and the ROS 2 standard messages
/// (Ros2Bridge). Three threads: one folds inputs into the map, one answers requests, so that
/// queries are answered while a scan is folded in, one publishes grids and markers.
/// Every request is answered, with its result or a status and message; a malformed sample is
/// refused and counted, never fatal.
class DdsServer {
 public:
  struct Options {
    std::optional<uint32_t> domain;  ///< DDS domain id; none: the configuration's (or 0)
    std::string map_frame = "map";   ///< frame_id of outgoing samples, root of the TF lookups
    ros2::Ros2Options ros2;          ///< standard ROS 2 messages in and out (Ros2Bridge)
  };

  /// Creates every entity. @throws DdsError when Cyclone DDS refuses one
  DdsServer(server::MapService& service, Options options);
  ~DdsServer();
  DdsServer(const DdsServer&) = delete;
  DdsServer& operator=(const DdsServer&) = delete;

  /// Starts the input and request threads.
  void start();
  /// Wakes both threads through a guard condition and joins them. Idempotent.
  void stop();
  /// Publishes the status sample now (transient-local: late readers get the last one).
  void publishStatus();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace octotrav::dds
