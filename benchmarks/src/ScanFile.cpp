#include "ScanFile.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "octree_trav/util/AtomicFile.h"

namespace octotrav::bench {

namespace {
constexpr char kMagic[8] = {'O', 'T', 'S', 'C', 'A', 'N', 'S', '1'};

template <typename T>
void put(std::ofstream& f, T v) {
  f.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
}  // namespace

Status writeScanFile(const std::string& path, const std::vector<RecordedScan>& scans) {
  return util::writeFileAtomically(path, "scans", [&scans](const std::string& temp) {
    std::ofstream f(temp, std::ios::binary | std::ios::trunc);
    if (!f) return Status::io("writeScanFile: cannot open '" + temp + "'");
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
    f.close();
    if (!f) return Status::io("writeScanFile: writing '" + temp + "' failed");
    return Status::ok();
  });
}

namespace {
// A scan's record: stamp and pose (8 float64), point count (uint32), then the points.
constexpr std::size_t kScanHeaderBytes = 8 * sizeof(double) + sizeof(uint32_t);
constexpr std::size_t kPointBytes = 3 * sizeof(float);

template <typename T>
T load(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}
}  // namespace

Result<ScanFileReader> ScanFileReader::open(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Status::io("readScanFile: cannot open '" + path + "'");
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return Status::io("readScanFile: '" + path + "' is not a regular file");
  }
  ScanFileReader r;
  r.bytes_ = static_cast<std::size_t>(st.st_size);
  if (r.bytes_ > 0) {
    // Populated at once: one call maps the pages of the page cache, instead of a fault each.
    void* m = ::mmap(nullptr, r.bytes_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (m == MAP_FAILED) {
      ::close(fd);
      return Status::io("readScanFile: cannot map '" + path + "'");
    }
    r.data_ = static_cast<const char*>(m);
  }
  ::close(fd);
  const std::size_t head = sizeof(kMagic) + sizeof(uint64_t);
  if (r.bytes_ < head || std::memcmp(r.data_, kMagic, sizeof(kMagic)) != 0) {
    return Status::invalid("readScanFile: '" + path + "' is not a scan file (bad header)");
  }
  const uint64_t count = load<uint64_t>(r.data_ + sizeof(kMagic));
  // A bad count only caps the reservation; the records themselves are counted.
  r.offsets_.reserve(static_cast<std::size_t>(std::min<uint64_t>(count, uint64_t{1} << 16)));
  std::size_t at = head;
  for (uint64_t k = 0; k < count; ++k) {
    if (r.bytes_ - at < kScanHeaderBytes) break;
    const uint32_t n = load<uint32_t>(r.data_ + at + 8 * sizeof(double));
    // A point count the rest of the file cannot hold is a damaged file, not an allocation.
    if ((r.bytes_ - at - kScanHeaderBytes) / kPointBytes < n) break;
    r.offsets_.push_back(at);
    at += kScanHeaderBytes + std::size_t{n} * kPointBytes;
  }
  if (r.offsets_.size() != count) {
    return Status::invalid("readScanFile: '" + path + "' ends after " +
                           std::to_string(r.offsets_.size()) + " of its " + std::to_string(count) +
                           " scans");
  }
  return r;
}

ScanFileReader::ScanFileReader(ScanFileReader&& other) noexcept
    : data_(other.data_), bytes_(other.bytes_), offsets_(std::move(other.offsets_)) {
  other.data_ = nullptr;
  other.bytes_ = 0;
}

ScanFileReader& ScanFileReader::operator=(ScanFileReader&& other) noexcept {
  if (this != &other) {
    if (data_) ::munmap(const_cast<char*>(data_), bytes_);
    data_ = other.data_;
    bytes_ = other.bytes_;
    offsets_ = std::move(other.offsets_);
    other.data_ = nullptr;
    other.bytes_ = 0;
  }
  return *this;
}

ScanFileReader::~ScanFileReader() {
  if (data_) ::munmap(const_cast<char*>(data_), bytes_);
}

void ScanFileReader::read(std::size_t i, RecordedScan& out) const {
  const char* p = data_ + offsets_.at(i);
  double v[8];
  std::memcpy(v, p, sizeof(v));
  out.stamp_s = v[0];
  out.T_W_S =
      octomap::pose6d(octomap::point3d(float(v[1]), float(v[2]), float(v[3])),
                      octomath::Quaternion(float(v[4]), float(v[5]), float(v[6]), float(v[7])));
  const uint32_t n = load<uint32_t>(p + 8 * sizeof(double));
  const char* xyz = p + kScanHeaderBytes;
  out.points_sensor.clear();
  out.points_sensor.reserve(n);
  for (uint32_t k = 0; k < n; ++k, xyz += kPointBytes) {
    float q[3];
    std::memcpy(q, xyz, sizeof(q));
    out.points_sensor.push_back(q[0], q[1], q[2]);
  }
}

Result<std::vector<RecordedScan>> readScanFile(const std::string& path) {
  auto reader = ScanFileReader::open(path);
  if (!reader) return reader.status();
  std::vector<RecordedScan> scans;
  // octomap::Pointcloud has no move constructor and copies point by point: each scan is built in
  // place, so that growing the list never copies one.
  scans.reserve(reader->size());
  for (std::size_t i = 0; i < reader->size(); ++i) reader->read(i, scans.emplace_back());
  return scans;
}

}  // namespace octotrav::bench
