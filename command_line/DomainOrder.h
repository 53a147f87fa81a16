#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "octree_trav/Status.h"

namespace octotrav::command_line {

/// The DDS domain id a program uses, and what chose it.
struct DomainChoice {
  /// None: Cyclone DDS's default domain, i.e. the configuration file's, else 0.
  std::optional<uint32_t> id;
  /// "--domain", "ROS_DOMAIN_ID" or "configuration".
  std::string source;
};

/// A domain id written as digits only (no sign, no space), 0..232: the RTPS port mapping's
/// limit. None for anything else.
std::optional<uint32_t> parseDomainId(const std::string& text);

/// The domain order: the `--domain` option wins, then the environment's ROS_DOMAIN_ID (null or
/// empty: not set), then the Cyclone DDS configuration, then 0. A ROS_DOMAIN_ID that is
/// consulted and is not a domain id is refused with a message naming it.
Result<DomainChoice> chooseDomain(std::optional<uint32_t> option, const char* ros_domain_id);

}  // namespace octotrav::command_line
