#include "scenarios/TactileSimulator.h"

#include <algorithm>
#include <cmath>

namespace octotrav::scenarios {

namespace {
constexpr double kGravity = 9.80665;  // m/s^2
}  // namespace

Result<std::unique_ptr<TactileSimulator>> TactileSimulator::create(
    const RobotParams& params, std::shared_ptr<const robot::RobotModel> model,
    std::shared_ptr<const SolidBvh> scene) {
  if (!scene) return Status::invalid("TactileSimulator: no scene");
  if (!(params.robot_mass_kg > 0.0))
    return Status::invalid("TactileSimulator: the robot's mass must be positive");
  if (params.calibration_path.empty())
    return Status::invalid("TactileSimulator: the robot config names no calibration file");
  auto cal = tactile::PadCalibration::loadCsv(params.calibration_path);
  if (!cal) return cal.status();
  auto reg = tactile::ModuleRegistry::fromParams(params);
  if (!reg) return reg.status();
  if (reg->pads().empty()) return Status::invalid("TactileSimulator: the robot has no pads");
  auto kin = tactile::ContactKinematics::create(std::move(model), *reg);
  if (!kin) return kin.status();
  return std::unique_ptr<TactileSimulator>(
      new TactileSimulator(std::move(reg.value()), std::move(kin.value()), std::move(cal.value()),
                           params.robot_mass_kg * kGravity, std::move(scene)));
}

TactileSimulator::TactileSimulator(tactile::ModuleRegistry registry,
                                   tactile::ContactKinematics kinematics,
                                   tactile::PadCalibration calibration, double weight_n,
                                   std::shared_ptr<const SolidBvh> scene)
    : registry_(std::move(registry)),
      kinematics_(std::move(kinematics)),
      calibration_(std::move(calibration)),
      weight_n_(weight_n),
      scene_(std::move(scene)) {}

double TactileSimulator::penetration(const Eigen::Vector3d& p) const {
  for (const Eigen::Vector2d& iv : scene_->columnIntervals(p.x(), p.y())) {
    if (p.z() >= iv.x() && p.z() < iv.y()) return iv.y() - p.z();
  }
  return 0.0;
}

tactile::RobotFrame TactileSimulator::frame(const Eigen::Isometry3d& T_W_B,
                                            const tactile::FlipperAngles& angles, double stamp_s,
                                            SimulatedPress* press) const {
  const std::vector<tactile::PadInfo>& pads = registry_.pads();
  // Penetration of every cell first: the stiffness is common to all pads in contact.
  std::vector<std::vector<double>> depth(pads.size());
  double depth_area = 0.0;
  int in_contact = 0;
  for (std::size_t k = 0; k < pads.size(); ++k) {
    const tactile::PadInfo& pad = pads[k];
    depth[k].assign(static_cast<std::size_t>(pad.geometry.cells()), 0.0);
    auto pts = kinematics_.contactPointsBase(pad, angles);
    if (!pts) continue;  // checked at creation; a pad that cannot be placed presses nothing
    for (std::size_t i = 0; i < pts->size(); ++i) {
      const double d = penetration(T_W_B * (*pts)[i]);
      depth[k][i] = d;
      if (d > 0.0) {
        depth_area += d * pad.geometry.cellArea();
        ++in_contact;
      }
    }
  }
  const double stiffness = depth_area > 0.0 ? weight_n_ / depth_area : 0.0;  // N/m^3

  tactile::RobotFrame out;
  SimulatedPress sp;
  for (std::size_t k = 0; k < pads.size(); ++k) {
    const tactile::PadInfo& pad = pads[k];
    tactile::ModuleFrame f;
    f.module_id = pad.id;
    f.stamp_s = stamp_s;
    f.rows = pad.geometry.rows;
    f.cols = pad.geometry.cols;
    f.raw.assign(depth[k].size(), 0.0);
    std::vector<double> kpa(depth[k].size(), 0.0);
    int cells = 0;
    for (int r = 0; r < f.rows; ++r) {
      for (int c = 0; c < f.cols; ++c) {
        const std::size_t i = static_cast<std::size_t>(r * f.cols + c);
        if (!(depth[k][i] > 0.0)) continue;
        ++cells;
        const double p_kpa = stiffness * depth[k][i] * 1e-3;
        kpa[i] = p_kpa;
        sp.total_force_n += p_kpa * 1e3 * pad.geometry.cellArea();
        const double top = calibration_.cellSaturationRaw(pad, r, c);
        if (p_kpa >= calibration_.cellPressureKpa(pad, r, c, top)) ++sp.saturated_cells;
        // Whole ADC counts, as the pads send them; never past the saturation value.
        f.raw[i] = std::min(top, std::round(calibration_.rawForPressure(pad, r, c, p_kpa)));
      }
    }
    sp.pad_cells.push_back(cells);
    sp.pad_kpa.push_back(std::move(kpa));
    out.modules.push_back(std::move(f));
  }
  sp.cells_in_contact = in_contact;
  if (press) *press = std::move(sp);
  return out;
}

}  // namespace octotrav::scenarios
