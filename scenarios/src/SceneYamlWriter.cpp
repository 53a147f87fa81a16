#include "scenarios/SceneYamlWriter.h"

#include <cmath>
#include <cstdio>

namespace octotrav::scenarios {

std::string SceneYamlWriter::num(double v) {
  char b[48];
  const double r = std::round(v * 1000.0) / 1000.0;
  std::snprintf(b, sizeof(b), "%.3f", r == 0.0 ? 0.0 : r);
  return b;
}

std::string SceneYamlWriter::list(std::initializer_list<double> v) {
  std::string s = "[";
  for (const double* p = v.begin(); p != v.end(); ++p) {
    if (p != v.begin()) s += ", ";
    s += num(*p);
  }
  return s + "]";
}

void SceneYamlWriter::comment(const std::string& text) { out_ << "# " << text << "\n"; }

void SceneYamlWriter::key(const std::string& key, const std::string& value) {
  out_ << key << ": " << value << "\n";
}

void SceneYamlWriter::beginList(const std::string& key) { out_ << key << ":\n"; }

void SceneYamlWriter::item(const std::string& text) { out_ << "  - " << text << "\n"; }

}  // namespace octotrav::scenarios
