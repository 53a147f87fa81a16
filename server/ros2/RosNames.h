#pragma once

#include <cctype>
#include <string>

namespace octotrav::ros2 {

/// Checks a ROS 2 topic name as the command line takes it (without "rt/"): tokens of letters,
/// digits and '_' separated by single '/', a token not starting with a digit; one leading '/'
/// is allowed (it is dropped). @return an empty string when fine, otherwise what is wrong
inline std::string rosTopicProblem(const std::string& name) {
  const std::string n = !name.empty() && name[0] == '/' ? name.substr(1) : name;
  if (n.empty()) return "is empty";
  if (n.rfind("rt/", 0) == 0) return "starts with 'rt/': give the ROS name, the server adds it";
  if (n.back() == '/') return "ends with '/'";
  bool token_start = true;
  for (char c : n) {
    if (c == '/') {
      if (token_start) return "has an empty token ('//')";
      token_start = true;
      continue;
    }
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') {
      return std::string("has the character '") + c + "' (letters, digits, '_' and '/' only)";
    }
    if (token_start && std::isdigit(static_cast<unsigned char>(c))) {
      return "has a token starting with a digit";
    }
    token_start = false;
  }
  return {};
}

/// The DDS topic of a ROS 2 topic name: "velodyne_points" -> "rt/velodyne_points".
inline std::string ddsTopicOf(const std::string& ros_name) {
  return "rt/" + (!ros_name.empty() && ros_name[0] == '/' ? ros_name.substr(1) : ros_name);
}

/// Checks a tf2 frame id: not empty, no leading '/' (tf2 refuses it), no white space.
inline std::string frameProblem(const std::string& frame) {
  if (frame.empty()) return "is empty";
  if (frame[0] == '/') return "starts with '/' (tf2 frame ids do not)";
  for (char c : frame) {
    if (std::isspace(static_cast<unsigned char>(c)) ||
        !std::isprint(static_cast<unsigned char>(c))) {
      return "has white space or a control character";
    }
  }
  return {};
}

}  // namespace octotrav::ros2
