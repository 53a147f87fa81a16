#include "CliSupport.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>

namespace octotrav::cli {

int failUsage(const std::string& command, const std::string& message) {
  std::cerr << "octotrav " << command << ": " << message << "\n";
  return kExitBadInput;
}

bool parseFiniteDouble(const std::string& text, double& out) {
  if (text.empty()) return false;
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0' || errno == ERANGE || !std::isfinite(v)) return false;
  out = v;
  return true;
}

bool parsePositiveOption(const std::string& option, const std::string& text, double& out,
                         std::string& error) {
  double v = 0;
  if (!parseFiniteDouble(text, v) || v <= 0) {
    error = option + " needs a positive finite number, got '" + text + "'";
    return false;
  }
  out = v;
  return true;
}

std::vector<std::string> splitCommas(const std::string& text) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : text) {
    if (c == ',') {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  parts.push_back(cur);
  return parts;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool stderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

}  // namespace octotrav::cli
