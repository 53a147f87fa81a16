#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

namespace octotrav::robot {

/// One mapping of the robot YAML with typed, checked reads. Every read records the key, so
/// that finish() can refuse the keys nobody asked for (typos). Errors throw ConfigError with
/// a message naming the file, the line and the full key path ("body.footprint_radius_m").
class YamlSection {
 public:
  /// `node` must be a mapping (or undefined: an absent optional section, whose reads all
  /// return their defaults). `path` is the key path of the section ("" for the root).
  YamlSection(YAML::Node node, std::string path, std::string file);

  bool present() const { return node_.IsDefined(); }
  bool has(const std::string& key) const;

  double requiredDouble(const std::string& key);
  double optionalDouble(const std::string& key, double fallback);
  int requiredInt(const std::string& key);
  int optionalInt(const std::string& key, int fallback);
  std::string requiredString(const std::string& key);
  std::string optionalString(const std::string& key, const std::string& fallback);
  /// A nested mapping; requiredSection throws when it is absent.
  YamlSection requiredSection(const std::string& key);
  YamlSection optionalSection(const std::string& key);
  /// A sequence of mappings, one section each (path "key[i]").
  std::vector<YamlSection> requiredSectionList(const std::string& key);
  /// The keys of the section in file order (for maps of free names, e.g. flipper joints).
  std::vector<std::string> keys() const;

  /// Refuses every key of this mapping that was not read.
  void finish() const;

  /// "key.path" of `key` inside this section.
  std::string keyPath(const std::string& key) const;
  /// "<file>:<line>" of `key` (or of the section when `key` is empty or absent).
  std::string where(const std::string& key = "") const;
  /// Throws ConfigError(kInvalidArgument) "<where>: '<key.path>' <problem>".
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

 private:
  YAML::Node valueOf(const std::string& key);  // records the key; throws when absent
  YAML::Node scalarOf(const std::string& key);

  YAML::Node node_;
  std::string path_;
  std::string file_;
  std::set<std::string> read_;
};

}  // namespace octotrav::robot
