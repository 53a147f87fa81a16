#pragma once

#include <string>

namespace octotrav::dds {

/// Topic and service names as ROS 2 maps them onto DDS (docs/design.md section 4).
struct Names {
  static constexpr const char* kScan = "rt/octotrav/scan";
  static constexpr const char* kPose = "rt/octotrav/pose";
  static constexpr const char* kFlippers = "rt/octotrav/flippers";
  static constexpr const char* kTactile = "rt/octotrav/tactile";
  static constexpr const char* kUpdates = "rt/octotrav/updates";
  static constexpr const char* kStatus = "rt/octotrav/status";

  /// Request topic of service /octotrav/<service>.
  static std::string request(const std::string& service) {
    return "rq/octotrav/" + service + "Request";
  }
  /// Reply topic of service /octotrav/<service>.
  static std::string reply(const std::string& service) {
    return "rr/octotrav/" + service + "Reply";
  }
};

/// Sizes of the wire that both sides rely on.
struct WireLimits {
  static constexpr unsigned kFlippers = 4;  ///< fl, fr, bl, br
};

}  // namespace octotrav::dds
