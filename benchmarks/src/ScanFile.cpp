#include "ScanFile.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace octotrav::bench {

namespace {
constexpr char kMagic[8] = {'O', 'T', 'S', 'C', 'A', 'N', 'S', '1'};

template <typename T>
void put(std::ofstream& f, T v) {
  f.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <typename T>
bool get(std::ifstream& f, T& v) {
  return static_cast<bool>(f.read(reinterpret_cast<char*>(&v), sizeof(T)));
}
}  // namespace

Status writeScanFile(const std::string& path, const std::vector<RecordedScan>& scans) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) return Status::io("writeScanFile: cannot create '" + tmp + "'");
    f.write(kMagic, sizeof(kMagic));
    put<uint64_t>(f, scans.size());
    for (const RecordedScan& s : scans) {
      put<double>(f, s.stamp_s);
      const auto& t = s.T_W_S.trans();
      const auto& q = s.T_W_S.rot();
      for (double v : {double(t.x()), double(t.y()), double(t.z()), double(q.u()), double(q.x()),
                       double(q.y()), double(q.z())})
        put<double>(f, v);
      put<uint32_t>(f, static_cast<uint32_t>(s.points_sensor.size()));
      for (std::size_t i = 0; i < s.points_sensor.size(); ++i) {
        const auto& p = s.points_sensor[i];
        put<float>(f, p.x());
        put<float>(f, p.y());
        put<float>(f, p.z());
      }
    }
    if (!f.flush()) return Status::io("writeScanFile: writing '" + tmp + "' failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    return Status::io("writeScanFile: cannot rename '" + tmp + "' to '" + path + "'");
  }
  return Status::ok();
}

Result<std::vector<RecordedScan>> readScanFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return Status::io("readScanFile: cannot open '" + path + "'");
  f.seekg(0, std::ios::end);
  const std::streamoff file_size = f.tellg();
  f.seekg(0, std::ios::beg);
  char magic[8];
  uint64_t count = 0;
  if (!f.read(magic, sizeof(magic)) || std::memcmp(magic, kMagic, sizeof(kMagic)) != 0 ||
      !get(f, count)) {
    return Status::invalid("readScanFile: '" + path + "' is not a scan file (bad header)");
  }
  std::vector<RecordedScan> scans;
  // octomap::Pointcloud has no move constructor and copies point by point: each scan is built in
  // place, so that growing the list never copies one (a bad count only caps the reservation).
  scans.reserve(static_cast<std::size_t>(std::min<uint64_t>(count, uint64_t{1} << 16)));
  for (uint64_t k = 0; k < count; ++k) {
    RecordedScan& s = scans.emplace_back();
    double v[7];
    uint32_t n = 0;
    bool ok = get(f, s.stamp_s);
    for (double& x : v) ok = ok && get(f, x);
    // A point count the rest of the file cannot hold is a damaged file, not an allocation.
    if (!ok || !get(f, n) || std::streamoff{n} * 12 > file_size - f.tellg()) {
      scans.pop_back();
      break;
    }
    s.T_W_S =
        octomap::pose6d(octomap::point3d(float(v[0]), float(v[1]), float(v[2])),
                        octomath::Quaternion(float(v[3]), float(v[4]), float(v[5]), float(v[6])));
    std::vector<float> xyz(3 * std::size_t{n});
    if (!f.read(reinterpret_cast<char*>(xyz.data()), std::streamsize(xyz.size() * sizeof(float)))) {
      scans.pop_back();
      break;
    }
    s.points_sensor.reserve(n);
    for (uint32_t i = 0; i < n; ++i)
      s.points_sensor.push_back(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  }
  if (scans.size() != count) {
    return Status::invalid("readScanFile: '" + path + "' ends after " +
                           std::to_string(scans.size()) + " of its " + std::to_string(count) +
                           " scans");
  }
  return scans;
}

}  // namespace octotrav::bench
