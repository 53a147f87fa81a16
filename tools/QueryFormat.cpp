#include "QueryFormat.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include "octree_trav/TravOcTreeNode.h"

namespace octotrav::cli {

namespace {

// Fixed decimals, with -0.000 printed as 0.000 so that equal places print equal.
std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s(buf);
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string fixedOr(double v, int decimals, const char* none) {
  return std::isfinite(v) ? fixed(v, decimals) : std::string(none);
}

std::vector<std::string> flagNames(uint8_t flags) {
  std::vector<std::string> names;
  if (flags & kFlagTouched) names.emplace_back("touched");
  if (flags & kFlagFilled) names.emplace_back("filled");
  if (flags & kFlagInferred) names.emplace_back("inferred");
  return names;
}

}  // namespace

std::string formatAnswerText(const VoxelAnswer& a) {
  std::string flags;
  for (const std::string& n : flagNames(a.flags)) flags += (flags.empty() ? "" : ",") + n;
  if (flags.empty()) flags = "-";
  return fixed(a.x, 3) + " " + fixed(a.y, 3) + " " + fixed(a.z, 3) + " " + toString(a.state) + " " +
         fixedOr(a.t, 4, "nan") + " " + fixedOr(a.sigma2, 6, "nan") + " " + flags;
}

std::string formatAnswerJson(const VoxelAnswer& a) {
  std::string flags;
  for (const std::string& n : flagNames(a.flags))
    flags += (flags.empty() ? "\"" : ",\"") + n + "\"";
  return "{\"x\":" + fixed(a.x, 3) + ",\"y\":" + fixed(a.y, 3) + ",\"z\":" + fixed(a.z, 3) +
         ",\"state\":\"" + toString(a.state) + "\",\"t\":" + fixedOr(a.t, 4, "null") +
         ",\"sigma2\":" + fixedOr(a.sigma2, 6, "null") + ",\"flags\":[" + flags + "]}";
}

}  // namespace octotrav::cli
