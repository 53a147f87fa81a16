#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "octree_trav/Status.h"

namespace octotrav::server {

/// The command line of octotrav-server (DESIGN.md section 5).
struct ServerOptions {
  std::string robot;               ///< --robot CONFIG (empty: the shipped default)
  std::string map;                 ///< --map MAP.ot, loaded at start
  std::string save_to;             ///< --save-to MAP.ot (default: the --map file)
  double autosave_s = 0;           ///< --autosave SECONDS, 0: off
  std::optional<uint32_t> domain;  ///< --domain N (wins over the Cyclone configuration)
  bool help = false;

  /// Parses argv; a bad option or value gives a message naming it.
  static Result<ServerOptions> parse(const std::vector<std::string>& args);
  static const char* usage();
};

}  // namespace octotrav::server
