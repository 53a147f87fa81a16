#pragma once

#include <initializer_list>
#include <sstream>
#include <string>

namespace octotrav::scenarios {

/// Writes a scene file (docs/scenarios.md, "Scene files") line by line, numbers in millimetres'
/// precision, so that a generated world is a scene file like any other: what is run is exactly
/// what the file says.
class SceneYamlWriter {
 public:
  /// A number as the file holds it (3 decimals, no "-0.000").
  static std::string num(double v);
  /// A flow list of numbers: [a, b, ...].
  static std::string list(std::initializer_list<double> v);

  void comment(const std::string& text);
  /// `key: value` at the top level.
  void key(const std::string& key, const std::string& value);
  /// Starts a top-level list (`key:`), its items added with item().
  void beginList(const std::string& key);
  /// `  - text` in the current list.
  void item(const std::string& text);

  std::string text() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

}  // namespace octotrav::scenarios
