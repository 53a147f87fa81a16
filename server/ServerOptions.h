#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "octree_trav/Status.h"
#include "server/LogLevel.h"
#include "server/ros2/Ros2Options.h"

namespace octotrav::server {

/// The command line of octotrav-server (docs/dds.md).
struct ServerOptions {
  std::string robot;               ///< --robot CONFIG (empty: the shipped default)
  std::string map;                 ///< --map MAP.ot, loaded at start
  std::string save_to;             ///< --save-to MAP.ot (default: the --map file)
  double autosave_s = 0;           ///< --autosave SECONDS, 0: off
  unsigned refresh_every = 1;      ///< --refresh-every N: traversability update every N scans
  unsigned refresh_idle_ms = 200;  ///< --refresh-idle-ms M: pending scans folded in, 0: off
  unsigned threads = 0;            ///< --threads N|auto: a scan's insertion and update; 0 auto
  bool prediction_memo = true;     ///< --prediction-memo on|off: predictions kept
  /// --domain N; without it ROS_DOMAIN_ID, then the configuration (command_line/DomainOrder.h).
  std::optional<uint32_t> domain;
  LogLevel log_level = LogLevel::kInfo;  ///< --log-level error|warn|info|debug
  std::string map_frame = "map";  ///< --map-frame: frame of the map in outgoing samples and TF
  ros2::Ros2Options ros2;         ///< --cloud-topic, --floors, ... (ROS 2 robots)
  bool help = false;              ///< -h, --help: print usage() and exit 0
  bool version = false;           ///< --version: print the project version and exit 0

  /// Parses argv (without the program name); a bad option or value gives a message naming it.
  static Result<ServerOptions> parse(const std::vector<std::string>& args);
  /// The help: every option with what it does.
  static std::string usage();
};

}  // namespace octotrav::server
