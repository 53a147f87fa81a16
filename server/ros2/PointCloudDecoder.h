#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "octree_trav/Status.h"

namespace octotrav::ros2 {

/// sensor_msgs/PointField's datatype constants.
enum PointFieldType : uint8_t {
  kInt8 = 1,
  kUint8 = 2,
  kInt16 = 3,
  kUint16 = 4,
  kInt32 = 5,
  kUint32 = 6,
  kFloat32 = 7,
  kFloat64 = 8,
};

struct PointFieldIn {
  std::string name;
  uint32_t offset = 0;
  uint8_t datatype = 0;
  uint32_t count = 1;
};

/// A sensor_msgs/PointCloud2 without DDS: its layout and a view of its data (not owned).
struct PointCloudIn {
  uint32_t height = 0, width = 0;
  std::vector<PointFieldIn> fields;
  bool is_bigendian = false;
  uint32_t point_step = 0, row_step = 0;
  const uint8_t* data = nullptr;
  std::size_t size = 0;
};

struct DecodedCloud {
  std::vector<float> xyz;     ///< x0 y0 z0 x1 ... [m, the cloud's frame], NaN points kept
  std::size_t points = 0;     ///< height * width
  std::size_t nonfinite = 0;  ///< points with a NaN or infinite coordinate
};

/// Reads the x, y, z of every point of a PointCloud2: any layout whose x, y and z are float32
/// fields inside the point, organised (height > 1) or not, in either byte order. Other fields
/// are skipped. Points with NaN coordinates are kept (the map service drops and counts them, as
/// for every scan). A cloud whose layout cannot be read is refused with a message naming the
/// field or size at fault.
Result<DecodedCloud> decodePointCloud(const PointCloudIn& cloud, std::size_t max_points);

}  // namespace octotrav::ros2
