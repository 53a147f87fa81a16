#include "command_line/DomainOrder.h"

namespace octotrav::command_line {

std::optional<uint32_t> parseDomainId(const std::string& text) {
  if (text.empty() || text.size() > 3 ||
      text.find_first_not_of("0123456789") != std::string::npos) {
    return std::nullopt;
  }
  const unsigned long id = std::stoul(text);
  if (id > 232) return std::nullopt;
  return static_cast<uint32_t>(id);
}

Result<DomainChoice> chooseDomain(std::optional<uint32_t> option, const char* ros_domain_id) {
  if (option) return DomainChoice{option, "--domain"};
  if (ros_domain_id != nullptr && *ros_domain_id != '\0') {
    const std::optional<uint32_t> id = parseDomainId(ros_domain_id);
    if (!id) {
      return Status::invalid("ROS_DOMAIN_ID '" + std::string(ros_domain_id) +
                             "' is not a domain id 0..232");
    }
    return DomainChoice{id, "ROS_DOMAIN_ID"};
  }
  return DomainChoice{std::nullopt, "configuration"};
}

}  // namespace octotrav::command_line
