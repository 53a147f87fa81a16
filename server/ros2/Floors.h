#pragma once

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "octree_trav/Status.h"

namespace octotrav::ros2 {

/// A floor of --floors: its name (rt/octotrav/grid/<name>) and height of interest [m].
struct Floor {
  std::string name;
  double height = 0;
};

/// Parses "NAME:HEIGHT[,NAME:HEIGHT...]": names of letters, digits and '_' (they end a topic
/// name), heights finite numbers, no name twice. Header-only: the command line parser uses it.
inline Result<std::vector<Floor>> parseFloors(const std::string& text) {
  std::vector<Floor> out;
  std::set<std::string> names;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::size_t colon = item.find(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 >= item.size()) {
      return Status::invalid("--floors: '" + item + "' is not NAME:HEIGHT");
    }
    Floor f;
    f.name = item.substr(0, colon);
    for (char c : f.name) {
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') {
        return Status::invalid("--floors: floor name '" + f.name +
                               "' may hold only letters, digits and '_'");
      }
    }
    if (std::isdigit(static_cast<unsigned char>(f.name[0]))) {
      // A ROS 2 name token must not start with a digit.
      return Status::invalid("--floors: floor name '" + f.name + "' starts with a digit");
    }
    const std::string h = item.substr(colon + 1);
    char* end = nullptr;
    f.height = std::strtod(h.c_str(), &end);
    if (*end != '\0' || !std::isfinite(f.height)) {
      return Status::invalid("--floors: height '" + h + "' of floor '" + f.name +
                             "' is not a number [m]");
    }
    if (!names.insert(f.name).second) {
      return Status::invalid("--floors: floor '" + f.name + "' is given twice");
    }
    out.push_back(f);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace octotrav::ros2
