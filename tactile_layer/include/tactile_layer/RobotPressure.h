#pragma once

#include <optional>
#include <string>
#include <vector>

#include "octree_trav/Status.h"
#include "tactile_layer/FlipperBuffer.h"
#include "tactile_layer/ModuleRegistry.h"
#include "tactile_layer/PadCalibration.h"
#include "tactile_layer/PressureInterpolator.h"
#include "tactile_layer/TactileFrame.h"

namespace octotrav::tactile {

class ContactKinematics;

/// A rectangle in the robot's top view [m]: x forward, y to the left, base frame axes.
struct PlanRect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// One pad as the operator sees it: calibrated, refined and placed in the top view.
struct PadPressure {
  PadInfo pad;
  PressureMatrix matrix;
  RefinedGrid refined;
  PlanRect place;       ///< where the pad is drawn (flippers stretched out flat)
  double sign_x = 1.0;  ///< +1 when the pad's +x points forward in the top view, else -1
  double sign_y = 1.0;  ///< +1 when the pad's +y points left in the top view, else -1

  /// Top-view position of refined node (i, j) [m].
  double nodeX(int i) const;
  double nodeY(int j) const;
};

/// The whole robot's pressure distribution (paper Fig. 7): the chassis pad and, per flipper,
/// the side shown: the ground-facing side at the given flipper angles, or, without angles, the
/// side that carries more force (the bottom on a tie).
///
/// Top-view layout: with the robot model, every pad where the URDF puts it with all flippers at
/// 0 (stretched out), seen from above (pad axes as they point in the base frame). Without one,
/// a nominal layout: the chassis pad centred on the origin, each flipper's pad ahead of (fl, fr)
/// or behind (bl, br) the chassis, 2 cm from it, aligned with the chassis' left (fl, bl) or
/// right (fr, br) edge, pad axes along the base axes.
struct RobotPressure {
  std::vector<PadPressure> pads;
  InterpolationMethod method = InterpolationMethod::kCubic;

  const PadPressure* find(const std::string& pad_name) const;
  const PadPressure* flipper(const std::string& flipper) const;
  double maxPressure() const;

  /// Frames must be validated; of several frames of one module the last one counts.
  static RobotPressure build(const std::vector<std::pair<const PadInfo*, ModuleFrame>>& frames,
                             const PadCalibration& calibration, InterpolationMethod method,
                             const std::optional<FlipperAngles>& angles,
                             const ContactKinematics* kinematics);

  static constexpr double kFlipperGapM = 0.02;
};

}  // namespace octotrav::tactile
