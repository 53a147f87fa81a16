#include "command_line/UsageError.h"

#include <vector>

namespace octotrav::command_line {

namespace {

/// "unknown option '--x'" or "unexpected argument 'x'" for each left-over argument.
std::string describeExtras(const std::vector<std::string>& extras) {
  std::string out;
  for (const std::string& a : extras) {
    if (!out.empty()) out += "; ";
    const bool option = a.size() > 1 && a[0] == '-';
    out += (option ? "unknown option '" : "unexpected argument '") + a + "'";
  }
  return out;
}

}  // namespace

std::string describeUsageError(const CLI::ParseError& e, const CLI::App& app) {
  const std::string what = e.what();
  if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) {
    const std::vector<std::string> extras = app.remaining(true);
    if (!extras.empty()) return describeExtras(extras);
  }
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) != nullptr) {
    // CLI11 says "--map: 1 required TEXT missing" for an option given without its value.
    const std::size_t colon = what.find(": ");
    const std::string tail = " missing";
    if (colon != std::string::npos && what.size() > tail.size() &&
        what.compare(what.size() - tail.size(), tail.size(), tail) == 0) {
      return what.substr(0, colon) + " needs a value";
    }
  }
  return what;
}

}  // namespace octotrav::command_line
