#include "YamlSection.h"

#include <cmath>
#include <sstream>

#include "ConfigError.h"

namespace octotrav::robot {

namespace {
std::string lineOf(const YAML::Node& node) {
  // yaml-cpp marks count lines from 0; an undefined node has no mark.
  if (!node.IsDefined()) return "";
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return "";
  return ":" + std::to_string(mark.line + 1);
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "no value";
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    default:
      return "nothing";
  }
}
}  // namespace

YamlSection::YamlSection(YAML::Node node, std::string path, std::string file)
    : node_(std::move(node)), path_(std::move(path)), file_(std::move(file)) {
  if (node_.IsDefined() && !node_.IsMap()) {
    throw ConfigError(StatusCode::kInvalidArgument,
                      where() + ": '" + (path_.empty() ? std::string("<document>") : path_) +
                          "' must be a mapping of keys, got " + describe(node_));
  }
}

std::string YamlSection::keyPath(const std::string& key) const {
  if (key.empty()) return path_;
  return path_.empty() ? key : path_ + "." + key;
}

std::string YamlSection::where(const std::string& key) const {
  if (!key.empty() && has(key)) {
    const YAML::Node& self = node_;
    return file_ + lineOf(self[key]);
  }
  return file_ + lineOf(node_);
}

void YamlSection::fail(const std::string& key, const std::string& problem) const {
  throw ConfigError(StatusCode::kInvalidArgument,
                    where(key) + ": '" + keyPath(key) + "' " + problem);
}

bool YamlSection::has(const std::string& key) const {
  if (!node_.IsDefined()) return false;
  const YAML::Node& self = node_;
  return self[key].IsDefined();
}

YAML::Node YamlSection::valueOf(const std::string& key) {
  read_.insert(key);
  if (!has(key)) {
    const std::string in = path_.empty() ? "" : " (in '" + path_ + "')";
    throw ConfigError(StatusCode::kInvalidArgument,
                      where() + ": missing required key '" + keyPath(key) + "'" + in);
  }
  const YAML::Node& self = node_;
  return self[key];
}

YAML::Node YamlSection::scalarOf(const std::string& key) {
  YAML::Node value = valueOf(key);
  if (!value.IsScalar()) fail(key, "must be a single value, got " + describe(value));
  return value;
}

double YamlSection::requiredDouble(const std::string& key) {
  const YAML::Node value = scalarOf(key);
  double v = 0.0;
  try {
    v = value.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "must be a number, got " + describe(value));
  }
  if (!std::isfinite(v)) fail(key, "must be a finite number, got " + describe(value));
  return v;
}

double YamlSection::optionalDouble(const std::string& key, double fallback) {
  read_.insert(key);
  return has(key) ? requiredDouble(key) : fallback;
}

int YamlSection::requiredInt(const std::string& key) {
  const YAML::Node value = scalarOf(key);
  try {
    return value.as<int>();
  } catch (const YAML::Exception&) {
    fail(key, "must be a whole number, got " + describe(value));
  }
}

int YamlSection::optionalInt(const std::string& key, int fallback) {
  read_.insert(key);
  return has(key) ? requiredInt(key) : fallback;
}

std::string YamlSection::requiredString(const std::string& key) {
  const YAML::Node value = scalarOf(key);
  std::string s = value.Scalar();
  if (s.empty()) fail(key, "must not be empty");
  return s;
}

std::string YamlSection::optionalString(const std::string& key, const std::string& fallback) {
  read_.insert(key);
  return has(key) ? requiredString(key) : fallback;
}

YamlSection YamlSection::requiredSection(const std::string& key) {
  YAML::Node value = valueOf(key);
  if (!value.IsMap()) fail(key, "must be a mapping of keys, got " + describe(value));
  return YamlSection(value, keyPath(key), file_);
}

YamlSection YamlSection::optionalSection(const std::string& key) {
  read_.insert(key);
  if (!has(key)) return YamlSection(YAML::Node(YAML::NodeType::Undefined), keyPath(key), file_);
  return requiredSection(key);
}

std::vector<YamlSection> YamlSection::requiredSectionList(const std::string& key) {
  YAML::Node value = valueOf(key);
  if (!value.IsSequence()) fail(key, "must be a list, got " + describe(value));
  std::vector<YamlSection> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const YAML::Node item = value[i];
    const std::string item_path = keyPath(key) + "[" + std::to_string(i) + "]";
    if (!item.IsMap()) {
      throw ConfigError(StatusCode::kInvalidArgument, file_ + lineOf(item) + ": '" + item_path +
                                                          "' must be a mapping of keys, got " +
                                                          describe(item));
    }
    out.emplace_back(item, item_path, file_);
  }
  return out;
}

std::vector<std::string> YamlSection::keys() const {
  std::vector<std::string> out;
  if (!node_.IsDefined()) return out;
  for (const auto& entry : node_) out.push_back(entry.first.Scalar());
  return out;
}

void YamlSection::finish() const {
  if (!node_.IsDefined()) return;
  std::set<std::string> seen;
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    // yaml-cpp keeps one of two equal keys without a word; a repeated key is a mistake.
    if (!seen.insert(key).second) {
      throw ConfigError(StatusCode::kInvalidArgument, file_ + lineOf(entry.first) + ": key '" +
                                                          keyPath(key) + "' is given twice");
    }
    if (read_.count(key) != 0) continue;
    std::ostringstream known;
    for (auto it = read_.begin(); it != read_.end(); ++it)
      known << (it == read_.begin() ? "" : ", ") << *it;
    throw ConfigError(StatusCode::kInvalidArgument, file_ + lineOf(entry.first) +
                                                        ": unknown key '" + keyPath(key) +
                                                        "' (known keys here: " + known.str() + ")");
  }
}

}  // namespace octotrav::robot
