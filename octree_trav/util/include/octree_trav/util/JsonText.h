#pragma once

#include <string>

namespace octotrav::util {

/// `text` as a JSON string, quotes included: '"', '\' and control characters escaped (a path
/// may hold any of them).
std::string jsonString(const std::string& text);

}  // namespace octotrav::util
