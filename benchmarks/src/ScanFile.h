#pragma once

#include <octomap/Pointcloud.h>
#include <octomap/math/Pose6D.h>

#include <string>
#include <vector>

#include "octree_trav/Status.h"

namespace octotrav::bench {

/// One recorded scan: points in the sensor frame and the sensor pose in the map frame.
struct RecordedScan {
  double stamp_s = 0;
  octomap::pose6d T_W_S;
  octomap::Pointcloud points_sensor;
};

/// A compact binary file of recorded scans, so that every engine of a comparison reads exactly
/// the same input and none pays for simulating it. Layout (little-endian): "OTSCANS1", uint64
/// scan count, then per scan: float64 stamp, float64 x y z qw qx qy qz, uint32 n, n x float32
/// x y z.
Status writeScanFile(const std::string& path, const std::vector<RecordedScan>& scans);
/// Every scan of the file at once (a damaged file is refused as ScanFileReader::open says).
Result<std::vector<RecordedScan>> readScanFile(const std::string& path);

/// A scan file mapped into memory and checked whole when opened, its scans then copied out one
/// at a time into a scan the caller reuses. Reading the whole file into point clouds first cost
/// both engines of a comparison the same time, mostly page faults of fresh memory.
class ScanFileReader {
 public:
  /// Refuses a file that is not a scan file, and one whose scans end early or claim more
  /// points than the file holds, naming how many of its scans are whole.
  static Result<ScanFileReader> open(const std::string& path);
  ScanFileReader(ScanFileReader&& other) noexcept;
  ScanFileReader& operator=(ScanFileReader&& other) noexcept;
  ScanFileReader(const ScanFileReader&) = delete;
  ScanFileReader& operator=(const ScanFileReader&) = delete;
  ~ScanFileReader();

  std::size_t size() const { return offsets_.size(); }
  /// Scan i (< size()) into `out`, keeping the capacity of its point cloud.
  void read(std::size_t i, RecordedScan& out) const;

 private:
  ScanFileReader() = default;
  const char* data_ = nullptr;  // the mapping, bytes_ long
  std::size_t bytes_ = 0;
  std::vector<std::size_t> offsets_;  // where each scan's record starts
};

}  // namespace octotrav::bench
