#include "server/ros2/PointCloudDecoder.h"

#include <cmath>
#include <cstring>
#include <utility>

namespace octotrav::ros2 {
namespace {

const char* typeName(uint8_t t) {
  static const char* const names[] = {"?",     "INT8",   "UINT8",   "INT16",  "UINT16",
                                      "INT32", "UINT32", "FLOAT32", "FLOAT64"};
  return t <= kFloat64 ? names[t] : "unknown";
}

bool hostIsBigEndian() {
  const uint16_t one = 1;
  uint8_t first = 0;
  std::memcpy(&first, &one, 1);
  return first == 0;
}

float readFloat(const uint8_t* p, bool swap) {
  uint8_t b[4];
  std::memcpy(b, p, 4);
  if (swap) {
    std::swap(b[0], b[3]);
    std::swap(b[1], b[2]);
  }
  float v;
  std::memcpy(&v, b, 4);
  return v;
}

}  // namespace

Result<DecodedCloud> decodePointCloud(const PointCloudIn& c, std::size_t max_points) {
  const char* axes[3] = {"x", "y", "z"};
  uint32_t offset[3] = {0, 0, 0};
  std::string names;
  for (int a = 0; a < 3; ++a) {
    const PointFieldIn* found = nullptr;
    for (const PointFieldIn& f : c.fields) {
      if (f.name != axes[a]) continue;
      if (found != nullptr) {
        return Status::invalid(std::string("PointCloud2: field '") + axes[a] + "' appears twice");
      }
      found = &f;
    }
    if (found == nullptr) {
      for (const PointFieldIn& f : c.fields) names += (names.empty() ? "" : ", ") + f.name;
      return Status::invalid(std::string("PointCloud2: no field '") + axes[a] +
                             "' (fields: " + (names.empty() ? "none" : names) + ")");
    }
    if (found->datatype != kFloat32 || found->count < 1) {
      return Status::invalid(std::string("PointCloud2: field '") + axes[a] + "' is " +
                             typeName(found->datatype) + " x " + std::to_string(found->count) +
                             ", only FLOAT32 x 1 is read");
    }
    if (static_cast<uint64_t>(found->offset) + 4 > c.point_step) {
      return Status::invalid(std::string("PointCloud2: field '") + axes[a] + "' at offset " +
                             std::to_string(found->offset) + " does not fit in point_step " +
                             std::to_string(c.point_step));
    }
    offset[a] = found->offset;
  }
  // Rows of no points carry no bytes, so nothing below would bound a loop over them: a 61-byte
  // sample declaring 4e9 empty rows kept the decoder busy for seconds. An empty cloud has at most
  // one row.
  if (c.width == 0 && c.height > 1) {
    return Status::invalid("PointCloud2: height " + std::to_string(c.height) +
                           " rows of width 0 (an empty cloud has height 0 or 1)");
  }
  const uint64_t points = static_cast<uint64_t>(c.height) * c.width;
  if (points > max_points) {
    return Status::invalid("PointCloud2: " + std::to_string(points) + " points, at most " +
                           std::to_string(max_points));
  }
  if (static_cast<uint64_t>(c.width) * c.point_step > c.row_step) {
    return Status::invalid("PointCloud2: row_step " + std::to_string(c.row_step) +
                           " is less than width * point_step (" + std::to_string(c.width) + " * " +
                           std::to_string(c.point_step) + ")");
  }
  if (static_cast<uint64_t>(c.row_step) * c.height > c.size) {
    return Status::invalid("PointCloud2: data has " + std::to_string(c.size) +
                           " bytes, row_step * height is " +
                           std::to_string(static_cast<uint64_t>(c.row_step) * c.height));
  }
  DecodedCloud out;
  out.points = static_cast<std::size_t>(points);
  out.xyz.resize(3 * out.points);
  const bool swap = c.is_bigendian != hostIsBigEndian();
  float* dst = out.xyz.data();
  for (uint32_t r = 0; r < c.height; ++r) {
    const uint8_t* row = c.data + static_cast<std::size_t>(r) * c.row_step;
    for (uint32_t i = 0; i < c.width; ++i) {
      const uint8_t* p = row + static_cast<std::size_t>(i) * c.point_step;
      const float x = readFloat(p + offset[0], swap);
      const float y = readFloat(p + offset[1], swap);
      const float z = readFloat(p + offset[2], swap);
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) ++out.nonfinite;
      *dst++ = x;
      *dst++ = y;
      *dst++ = z;
    }
  }
  return out;
}

}  // namespace octotrav::ros2
