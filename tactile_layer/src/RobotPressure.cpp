#include "tactile_layer/RobotPressure.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "tactile_layer/ContactKinematics.h"

namespace octotrav::tactile {

double PadPressure::nodeX(int i) const {
  const PadGeometry& g = pad.geometry;
  const double local = -0.5 * g.size_x_m + 0.5 * g.pitchX() + i * g.pitchX() / refined.subdivisions;
  return 0.5 * (place.x0 + place.x1) + sign_x * local;
}

double PadPressure::nodeY(int j) const {
  const PadGeometry& g = pad.geometry;
  const double local = -0.5 * g.size_y_m + 0.5 * g.pitchY() + j * g.pitchY() / refined.subdivisions;
  return 0.5 * (place.y0 + place.y1) + sign_y * local;
}

const PadPressure* RobotPressure::find(const std::string& name) const {
  for (const auto& p : pads)
    if (p.pad.name == name) return &p;
  return nullptr;
}

const PadPressure* RobotPressure::flipper(const std::string& f) const {
  for (const auto& p : pads)
    if (p.pad.kind == PadKind::kFlipper && p.pad.flipper == f) return &p;
  return nullptr;
}

double RobotPressure::maxPressure() const {
  double m = 0.0;
  for (const auto& p : pads) m = std::max(m, p.matrix.maxPressure());
  return m;
}

namespace {

// Where a pad goes in the nominal layout (no robot model).
PlanRect nominalPlace(const PadInfo& pad, const PadGeometry& chassis) {
  const double hx = 0.5 * pad.geometry.size_x_m, hy = 0.5 * pad.geometry.size_y_m;
  if (pad.kind == PadKind::kChassis) return {-hx, -hy, hx, hy};
  const double cx = 0.5 * chassis.size_x_m, cy = 0.5 * chassis.size_y_m;
  const bool front = pad.flipper[0] == 'f';
  const bool left = pad.flipper[1] == 'l';
  const double x0 =
      front ? cx + RobotPressure::kFlipperGapM : -cx - RobotPressure::kFlipperGapM - 2 * hx;
  const double y0 = left ? cy - 2 * hy : -cy;
  return {x0, y0, x0 + 2 * hx, y0 + 2 * hy};
}

}  // namespace

RobotPressure RobotPressure::build(
    const std::vector<std::pair<const PadInfo*, ModuleFrame>>& frames,
    const PadCalibration& calibration, InterpolationMethod method,
    const std::optional<FlipperAngles>& angles, const ContactKinematics* kinematics) {
  RobotPressure out;
  out.method = method;
  // The last frame of each pad counts.
  std::map<std::string, std::pair<const PadInfo*, const ModuleFrame*>> last;
  for (const auto& f : frames) last[f.first->name] = {f.first, &f.second};
  PadGeometry chassis{kChassisRows, kChassisCols, kChassisSizeXm, kChassisSizeYm};
  if (last.count("chassis")) chassis = last["chassis"].first->geometry;

  std::vector<PadPressure> candidates;
  for (const auto& [name, pf] : last) {
    PadPressure p;
    p.pad = *pf.first;
    p.matrix = calibration.calibrate(*pf.second, p.pad);
    p.refined = PressureInterpolator::refine(p.matrix, method);
    p.place = nominalPlace(p.pad, chassis);
    if (kinematics) {
      auto T = kinematics->padPose(p.pad, FlipperAngles{0, 0, 0, 0});
      if (T) {
        const Eigen::Matrix3d R = T->linear();
        const Eigen::Vector3d c = T->translation();
        const double hx = 0.5 * (std::abs(R(0, 0)) * p.pad.geometry.size_x_m +
                                 std::abs(R(0, 1)) * p.pad.geometry.size_y_m);
        const double hy = 0.5 * (std::abs(R(1, 0)) * p.pad.geometry.size_x_m +
                                 std::abs(R(1, 1)) * p.pad.geometry.size_y_m);
        p.place = {c.x() - hx, c.y() - hy, c.x() + hx, c.y() + hy};
        p.sign_x = R(0, 0) < 0 ? -1.0 : 1.0;
        p.sign_y = R(1, 1) < 0 ? -1.0 : 1.0;
      }
    }
    candidates.push_back(std::move(p));
  }
  // One side per flipper: the ground-facing one, or the one carrying more force.
  for (auto& p : candidates) {
    if (p.pad.kind == PadKind::kFlipper) {
      const PadPressure* other = nullptr;
      for (const auto& q : candidates)
        if (&q != &p && q.pad.kind == PadKind::kFlipper && q.pad.flipper == p.pad.flipper)
          other = &q;
      if (other) {
        PadSide shown;
        if (angles) {
          shown = ContactKinematics::groundFacingSide(
              (*angles)[static_cast<std::size_t>(flipperIndex(p.pad.flipper))]);
        } else {
          const double mine = p.matrix.sumForce(), theirs = other->matrix.sumForce();
          shown = mine > theirs ? p.pad.side : (theirs > mine ? other->pad.side : PadSide::kBottom);
        }
        if (p.pad.side != shown) continue;
      }
    }
    out.pads.push_back(p);
  }
  // Chassis first, then flippers in flipperNames() order, for stable pictures and data.
  std::stable_sort(
      out.pads.begin(), out.pads.end(), [](const PadPressure& a, const PadPressure& b) {
        const int ia = a.pad.kind == PadKind::kChassis ? -1 : flipperIndex(a.pad.flipper);
        const int ib = b.pad.kind == PadKind::kChassis ? -1 : flipperIndex(b.pad.flipper);
        return ia < ib;
      });
  return out;
}

}  // namespace octotrav::tactile
