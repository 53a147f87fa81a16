#include "SensorPose.h"

#include <cmath>
#include <sstream>

#include "CliSupport.h"

namespace octotrav::cli {

Result<octomap::pose6d> parseSensorPose(const std::vector<std::string>& fields) {
  static const char* kNames[7] = {"x", "y", "z", "qw", "qx", "qy", "qz"};
  if (fields.size() != 7) {
    return Status::invalid("a pose needs 7 numbers x,y,z,qw,qx,qy,qz, got " +
                           std::to_string(fields.size()));
  }
  double v[7];
  for (int i = 0; i < 7; ++i) {
    if (!parseFiniteDouble(fields[i], v[i])) {
      return Status::invalid(std::string("pose field ") + kNames[i] + " is not a finite number: '" +
                             fields[i] + "'");
    }
  }
  const double norm = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
  if (std::fabs(norm - 1.0) > 1e-3) {
    std::ostringstream m;
    m << "quaternion (" << v[3] << ", " << v[4] << ", " << v[5] << ", " << v[6] << ") has norm "
      << norm << ", expected 1";
    return Status::invalid(m.str());
  }
  return octomap::pose6d(
      octomath::Vector3(static_cast<float>(v[0]), static_cast<float>(v[1]),
                        static_cast<float>(v[2])),
      octomath::Quaternion(static_cast<float>(v[3] / norm), static_cast<float>(v[4] / norm),
                           static_cast<float>(v[5] / norm), static_cast<float>(v[6] / norm)));
}

Result<octomap::pose6d> parseSensorPose(const std::string& comma_list) {
  return parseSensorPose(splitCommas(comma_list));
}

}  // namespace octotrav::cli
