// The only file of the command line that reads point clouds with PCL.
#include "PointCloudReader.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <sys/stat.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "CliSupport.h"

namespace octotrav::cli {

namespace {

// What a PCD header promises, read without PCL so that it can be held against the file size.
Status checkPcdHeader(const std::string& path, std::size_t file_size) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::size_t header_bytes = 0, points = 0, width = 0, height = 0, point_bytes = 0;
  std::vector<std::size_t> sizes, counts;
  std::string data;
  bool have_points = false;
  int lines = 0;
  while (std::getline(in, line) && lines++ < 64) {
    header_bytes += line.size() + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    auto readList = [&ls](std::vector<std::size_t>& out) {
      long long v = 0;
      while (ls >> v) out.push_back(v > 0 ? static_cast<std::size_t>(v) : 0);
    };
    if (key == "SIZE") {
      readList(sizes);
    } else if (key == "COUNT") {
      readList(counts);
    } else if (key == "WIDTH") {
      ls >> width;
    } else if (key == "HEIGHT") {
      ls >> height;
    } else if (key == "POINTS") {
      have_points = static_cast<bool>(ls >> points);
    } else if (key == "DATA") {
      ls >> data;
      break;
    }
  }
  if (data.empty()) return Status::badFile("'" + path + "' is not a PCD file (no DATA line)");
  if (!have_points) points = width * height;
  if (width == 0 || height == 0 || points != width * height) {
    return Status::badFile("'" + path + "': PCD header has WIDTH " + std::to_string(width) +
                           " x HEIGHT " + std::to_string(height) + " but POINTS " +
                           std::to_string(points));
  }
  if (sizes.empty()) return Status::badFile("'" + path + "': PCD header has no SIZE line");
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    point_bytes += sizes[i] * (i < counts.size() ? counts[i] : 1);
  }
  if (point_bytes == 0 || points > (std::size_t{1} << 34) / point_bytes) {
    return Status::badFile("'" + path + "': PCD header promises an impossible " +
                           std::to_string(points) + " points");
  }
  const std::size_t body = file_size > header_bytes ? file_size - header_bytes : 0;
  if (data == "binary" && points * point_bytes > body) {
    return Status::badFile("'" + path + "' is truncated: its header promises " +
                           std::to_string(points) + " points (" +
                           std::to_string(points * point_bytes) + " bytes), the file holds " +
                           std::to_string(body) + " bytes of data");
  }
  // Text needs at least two characters a point; compressed data cannot shrink past LZF's limit.
  if ((data == "ascii" && points * 2 > body + 1) ||
      (data == "binary_compressed" && points * point_bytes > body * 128 + 4096)) {
    return Status::badFile("'" + path + "' is truncated: its header promises " +
                           std::to_string(points) + " points in " + std::to_string(body) +
                           " bytes");
  }
  if (data != "binary" && data != "ascii" && data != "binary_compressed") {
    return Status::badFile("'" + path + "': unknown PCD DATA type '" + data + "'");
  }
  return Status::ok();
}

Status checkPlyHeader(const std::string& path, std::size_t file_size) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0) {
    return Status::badFile("'" + path + "' is not a PLY file (no 'ply' magic)");
  }
  int lines = 0;
  while (std::getline(in, line) && lines++ < 256) {
    std::istringstream ls(line);
    std::string a, b;
    long long n = 0;
    ls >> a;
    if (a == "end_header") return Status::ok();
    if (a == "element" && (ls >> b >> n) && b == "vertex" &&
        (n < 0 || static_cast<unsigned long long>(n) > file_size)) {
      return Status::badFile("'" + path + "' is truncated or corrupt: " + std::to_string(n) +
                             " vertices in " + std::to_string(file_size) + " bytes");
    }
  }
  return Status::badFile("'" + path + "': PLY header has no end_header");
}

// KITTI's Velodyne format (docs/design.md section 7): float32 x, y, z, remission per point, little
// endian, no header. The reflectance is not used.
constexpr std::size_t kKittiPointBytes = 16;

Status readKittiBin(const std::string& path, std::size_t file_size,
                    pcl::PointCloud<pcl::PointXYZ>& cloud) {
  static_assert(sizeof(float) == 4, "KITTI points are float32");
  if (file_size % kKittiPointBytes != 0) {
    return Status::badFile("'" + path + "' is not a KITTI .bin scan: its size " +
                           std::to_string(file_size) + " bytes is not a multiple of " +
                           std::to_string(kKittiPointBytes) + " (float32 x, y, z, remission)");
  }
  std::ifstream in(path, std::ios::binary);
  std::vector<char> bytes(file_size);
  if (!in || !in.read(bytes.data(), static_cast<std::streamsize>(file_size))) {
    return Status::badFile("'" + path + "' cannot be read");
  }
  const std::size_t n = file_size / kKittiPointBytes;
  cloud.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    float xyz[3];
    for (int c = 0; c < 3; ++c) {
      uint32_t u = 0;
      const auto* b = reinterpret_cast<const unsigned char*>(bytes.data() + i * kKittiPointBytes +
                                                             4 * static_cast<std::size_t>(c));
      u = static_cast<uint32_t>(b[0]) | static_cast<uint32_t>(b[1]) << 8 |
          static_cast<uint32_t>(b[2]) << 16 | static_cast<uint32_t>(b[3]) << 24;
      std::memcpy(&xyz[c], &u, sizeof(float));
    }
    cloud[i] = pcl::PointXYZ(xyz[0], xyz[1], xyz[2]);
  }
  return Status::ok();
}

Status checkXyzFields(const pcl::PCLPointCloud2& blob, const std::string& path) {
  for (const char* name : {"x", "y", "z"}) {
    bool found = false;
    for (const pcl::PCLPointField& f : blob.fields) {
      if (f.name == name) {
        if (f.datatype != pcl::PCLPointField::FLOAT32) {
          return Status::badFile("'" + path + "': field " + name + " is not float32");
        }
        found = true;
      }
    }
    if (!found) return Status::badFile("'" + path + "' has no field '" + name + "'");
  }
  const std::size_t n = static_cast<std::size_t>(blob.width) * blob.height;
  if (blob.data.size() < n * blob.point_step) {
    return Status::badFile("'" + path + "': point data is shorter than its header says");
  }
  return Status::ok();
}

// Drops or downsamples as readPointCloud() promises and hands the points over.
Result<LoadedCloud> finish(pcl::PointCloud<pcl::PointXYZ>::Ptr cloud, double voxel_m) {
  LoadedCloud out;
  out.points_in_file = cloud->size();
  if (voxel_m > 0) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr kept(new pcl::PointCloud<pcl::PointXYZ>);
    kept->reserve(cloud->size());
    for (const pcl::PointXYZ& p : cloud->points) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        ++out.removed_nonfinite;
      } else if (p.x == 0.f && p.y == 0.f && p.z == 0.f) {
        ++out.removed_no_return;
      } else {
        kept->push_back(p);
      }
    }
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    grid.setInputCloud(kept);
    const float leaf = static_cast<float>(voxel_m);
    grid.setLeafSize(leaf, leaf, leaf);
    pcl::PointCloud<pcl::PointXYZ> filtered;
    grid.filter(filtered);
    out.removed_by_voxel_grid = kept->size() - std::min(kept->size(), filtered.size());
    cloud->swap(filtered);
  }
  out.points.reserve(cloud->size());
  for (const pcl::PointXYZ& p : cloud->points) out.points.push_back(p.x, p.y, p.z);
  return out;
}

}  // namespace

Result<LoadedCloud> readPointCloud(const std::string& path, double voxel_m) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return Status::notFound("point cloud '" + path + "' not found");
  if (!S_ISREG(st.st_mode)) return Status::badFile("point cloud '" + path + "' is not a file");
  const std::size_t file_size = static_cast<std::size_t>(st.st_size);
  const bool is_ply = endsWith(path, ".ply") || endsWith(path, ".PLY");
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  if (isKittiScan(path)) {
    Status read = readKittiBin(path, file_size, *cloud);
    if (!read.isOk()) return read;
    return finish(cloud, voxel_m);
  }

  Status header = is_ply ? checkPlyHeader(path, file_size) : checkPcdHeader(path, file_size);
  if (!header.isOk()) return header;

  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0;
  int rc = -1;
  try {
    if (is_ply) {
      pcl::PLYReader reader;
      rc = reader.read(path, blob, origin, orientation, version);
    } else {
      pcl::PCDReader reader;
      rc = reader.read(path, blob, origin, orientation, version);
    }
  } catch (const std::exception& e) {
    return Status::badFile("'" + path + "' cannot be read: " + e.what());
  }
  if (rc < 0) return Status::badFile("'" + path + "' cannot be read as a point cloud");
  Status fields = checkXyzFields(blob, path);
  if (!fields.isOk()) return fields;

  pcl::fromPCLPointCloud2(blob, *cloud);
  return finish(cloud, voxel_m);
}

bool isKittiScan(const std::string& path) {
  return endsWith(path, ".bin") || endsWith(path, ".BIN");
}

}  // namespace octotrav::cli
