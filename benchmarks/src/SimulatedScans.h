#pragma once

#include <memory>
#include <string>

#include "ScanFile.h"
#include "octree_trav/RobotParams.h"
#include "octree_trav/Status.h"

namespace octotrav::bench {

/// Scans of a shipped scenario scene, simulated one at a time along the robot's path (the
/// scenario suite's VLP-16 and robot poser), so that a long run needs no file of its scans.
class SimulatedScans {
 public:
  struct Options {
    int max_scans = 0;       ///< 0: the whole path
    double speed_mps = 0.0;  ///< > 0: every way point's speed replaced (a slower, longer run)
  };

  /// @param scene a shipped scene's name or a scene file
  static Result<std::unique_ptr<SimulatedScans>> open(const std::string& scene,
                                                      const RobotParams& robot, Options options);
  ~SimulatedScans();

  /// Scans the path will give (after max_scans).
  int total() const;
  /// The next scan; false at the end of the path.
  bool next(RecordedScan& out);
  /// The scene's own resolution and range (0 when it leaves them to the robot config).
  double sceneResolution() const;
  double sceneMaxRange() const;

 private:
  struct Impl;
  explicit SimulatedScans(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace octotrav::bench
