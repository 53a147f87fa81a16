#pragma once

#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "octree_trav/RobotParams.h"
#include "octree_trav/Status.h"
#include "octree_trav/robot/RobotModel.h"
#include "scenarios/SolidBvh.h"
#include "tactile_layer/ContactKinematics.h"
#include "tactile_layer/ModuleRegistry.h"
#include "tactile_layer/PadCalibration.h"
#include "tactile_layer/TactileFrame.h"

namespace octotrav::scenarios {

/// What one simulated robot frame pressed (for tests and the report).
struct SimulatedPress {
  int cells_in_contact = 0;    ///< pad cells below the exact surface
  double total_force_n = 0.0;  ///< sum of pressure x cell area over every pad (before clipping)
  int saturated_cells = 0;     ///< cells whose pressure is beyond the calibrated response
  std::vector<int> pad_cells;  ///< cells in contact per pad, in registry order
  std::vector<std::vector<double>> pad_kpa;  ///< per pad, per cell [kPa] (before clipping)
};

/// Simulated tactile pads: every pad of the robot config, placed through the tactile layer's
/// own kinematics (URDF pad links, flipper joints at the given angles) at a base pose, pressed
/// against the scene's solids.
///
/// Contact model (docs/scenarios.md, "Simulated tactile pads"): the penetration of a pad cell is
/// how far its contact point lies below the top of the solid it is inside (vertical, 0 outside
/// every solid). The pads in contact are springs of one common stiffness k that carry the
/// robot's whole weight: p_i = k * d_i with k = m g / sum_j(d_j * A_j), so the forces sum to m g
/// (the tracks are not modelled: they carry no load here). Pressure becomes the pads' raw values
/// through the inverse of the calibration curves, rounded to whole ADC counts as the real
/// 8-bit pads send them; beyond the top of the response the raw value is the saturation value
/// (the real pads read saturated there, and calibration flags it).
class TactileSimulator {
 public:
  /// @param params the robot config (tactile modules, calibration, mass)
  static Result<std::unique_ptr<TactileSimulator>> create(
      const RobotParams& params, std::shared_ptr<const robot::RobotModel> model,
      std::shared_ptr<const SolidBvh> scene);

  /// The robot frame every module sends at this base pose (base_link in the map frame) and
  /// these flipper angles [rad]: one module frame per configured pad, all with the stamp.
  tactile::RobotFrame frame(const Eigen::Isometry3d& T_W_B, const tactile::FlipperAngles& angles,
                            double stamp_s, SimulatedPress* press = nullptr) const;

  /// Penetration of a point into the scene [m]: depth below the top of the solid it is in.
  double penetration(const Eigen::Vector3d& p_W) const;

  const tactile::ModuleRegistry& registry() const { return registry_; }
  const tactile::PadCalibration& calibration() const { return calibration_; }

 private:
  TactileSimulator(tactile::ModuleRegistry registry, tactile::ContactKinematics kinematics,
                   tactile::PadCalibration calibration, double weight_n,
                   std::shared_ptr<const SolidBvh> scene);

  tactile::ModuleRegistry registry_;
  tactile::ContactKinematics kinematics_;
  tactile::PadCalibration calibration_;
  double weight_n_;
  std::shared_ptr<const SolidBvh> scene_;
};

}  // namespace octotrav::scenarios
