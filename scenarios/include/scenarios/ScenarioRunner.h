#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "octree_trav/InsertionMode.h"
#include "octree_trav/RobotParams.h"
#include "octree_trav/Status.h"
#include "octree_trav/TraversabilityMap.h"
#include "scenarios/GroundTruth.h"
#include "scenarios/ScenarioScores.h"
#include "scenarios/Scene.h"
#include "scenarios/TactileScores.h"

namespace octotrav::scenarios {

struct RunOptions {
  int max_scans = 0;      ///< stop after this many scans (0: the whole path)
  bool progress = false;  ///< a progress line on stderr
  /// How scans are cast into the map; the exact per-ray path is the fast path's reference.
  InsertionMode insertion = InsertionMode::kFast;
};

/// Everything one run produced: the map, the truth, the scores and the verdict.
struct ScenarioResult {
  std::string name;
  SceneKind kind = SceneKind::kTraversable;
  double resolution_m = 0;
  int scans = 0;
  std::size_t rays = 0, returns = 0;
  double seconds_sensor = 0, seconds_insert = 0, seconds_truth = 0, seconds_score = 0;
  std::vector<ScoreSet> scores;               ///< "all" first, then one per level
  std::array<ScoreSet, kSurfaceKinds> kinds;  ///< per kind of surface, by SurfaceKind
  TactileScores tactile;  ///< the simulated pads (enabled when the scene has them)
  /// Missed expectations, each "<check>: <words>" (the check's name as checkExpectations gives
  /// it: f1, unsafe_share, hazard_recall, f1:deck, ...); empty: passed.
  std::vector<std::string> failures;
  std::unique_ptr<TraversabilityMap> map;
  std::unique_ptr<GroundTruth> truth;
  bool passed() const { return failures.empty(); }
};

/// The sensor in the footprint frame: from the robot's URDF (scene.sensor_link relative to
/// scene.footprint_link) when the robot config names a URDF with both links, else the scene's
/// own mount.
Eigen::Isometry3d sensorMount(const Scene& scene, const RobotParams& robot);

/// Computes the truth around the path, drives the robot along it, scanning at the sensor's rate,
/// inserts each scan into a fresh map while the rays mark what they observed of the truth, and
/// scores the map against the truth around the part of the path driven.
Result<ScenarioResult> runScenario(const Scene& scene, const RobotParams& robot,
                                   const RunOptions& options);

/// The scene's expectations against its scores; returns the misses, each "<check>: <words>".
std::vector<std::string> checkExpectations(const Scene& scene, const std::vector<ScoreSet>& s,
                                           const std::array<ScoreSet, kSurfaceKinds>& kinds = {});
/// The check a miss of checkExpectations names (the text before its first ": ").
std::string missedCheck(const std::string& miss);
/// The tactile expectations (scenes with simulated pads): something was touched, and every
/// touched voxel lies on the true ground.
std::vector<std::string> checkTactile(const TactileScores& t);

}  // namespace octotrav::scenarios
