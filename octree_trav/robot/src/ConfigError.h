#pragma once

#include <stdexcept>
#include <string>

#include "octree_trav/Status.h"

namespace octotrav::robot {

/// Thrown inside the loader only, caught at its boundary and turned into a Status: it keeps
/// the many "check and return" steps of reading a nested YAML file short.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(StatusCode code, const std::string& message)
      : std::runtime_error(message), code_(code) {}
  StatusCode code() const { return code_; }
  Status status() const { return Status(code_, what()); }

 private:
  StatusCode code_;
};

}  // namespace octotrav::robot
