#include "octree_trav/RobotParams.h"

#include <cmath>
#include <sstream>

namespace octotrav {

namespace {
bool positive(double v) { return std::isfinite(v) && v > 0.0; }
bool unit(double v) { return std::isfinite(v) && v >= 0.0 && v <= 1.0; }
std::string fmt(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}
}  // namespace

Status RobotParams::validate() const {
  auto bad = [](const std::string& key, double v, const std::string& why) {
    return Status::invalid("RobotParams: '" + key + "' is " + fmt(v) + ": " + why);
  };
  if (!positive(resolution_m)) return bad("resolution_m", resolution_m, "must be > 0");
  if (!positive(max_range_m)) return bad("max_range_m", max_range_m, "must be > 0");
  if (!(prob_hit > 0.5 && prob_hit < 1.0)) return bad("prob_hit", prob_hit, "must be in (0.5, 1)");
  if (!(prob_miss > 0.0 && prob_miss < 0.5))
    return bad("prob_miss", prob_miss, "must be in (0, 0.5)");
  if (!(clamp_min > 0.0 && clamp_min < clamp_max && clamp_max < 1.0))
    return bad("clamp_min", clamp_min, "needs 0 < clamp_min < clamp_max < 1");
  if (!positive(footprint_radius_m))
    return bad("footprint_radius_m", footprint_radius_m, "must be > 0");
  if (!positive(clearance_height_m))
    return bad("clearance_height_m", clearance_height_m, "must be > 0");
  if (!positive(step_critical_m)) return bad("step_critical_m", step_critical_m, "must be > 0");
  if (!(positive(slope_critical_rad) && slope_critical_rad < 1.5707963))
    return bad("slope_critical_rad", slope_critical_rad, "must be in (0, pi/2)");
  if (!positive(roughness_critical_m))
    return bad("roughness_critical_m", roughness_critical_m, "must be > 0");
  if (!unit(weight_step)) return bad("weight_step", weight_step, "must be in [0, 1]");
  if (!unit(weight_slope)) return bad("weight_slope", weight_slope, "must be in [0, 1]");
  if (!unit(weight_roughness))
    return bad("weight_roughness", weight_roughness, "must be in [0, 1]");
  const double wsum = weight_step + weight_slope + weight_roughness;
  if (std::abs(wsum - 1.0) > 1e-6)
    return bad("weight_step + weight_slope + weight_roughness", wsum, "the weights must sum to 1");
  if (!(t_threshold > 0.0 && t_threshold <= 1.0))
    return bad("t_threshold", t_threshold, "must be in (0, 1]");
  if (!positive(sigma2_threshold)) return bad("sigma2_threshold", sigma2_threshold, "must be > 0");
  if (!(m_free >= 0.0 && m_free < m_occ && m_occ <= 1.0))
    return bad("m_free", m_free, "needs 0 <= m_free < m_occ <= 1");
  if (step_critical_m >= clearance_height_m)
    return bad("step_critical_m", step_critical_m, "must be below clearance_height_m");
  if (!positive(neighbour_band_m)) return bad("neighbour_band_m", neighbour_band_m, "must be > 0");
  if (!positive(support_radius_max_m))
    return bad("support_radius_max_m", support_radius_max_m, "must be > 0");
  if (min_support_voxels < 3)
    return bad("min_support_voxels", min_support_voxels, "must be at least 3 (a plane)");
  if (!positive(prior_variance)) return bad("prior_variance", prior_variance, "must be > 0");
  if (prior_variance <= sigma2_threshold)
    return bad("prior_variance", prior_variance, "must exceed sigma2_threshold");
  if (!positive(measurement_variance))
    return bad("measurement_variance", measurement_variance, "must be > 0");
  if (!(std::isfinite(coverage_variance) && coverage_variance >= 0.0))
    return bad("coverage_variance", coverage_variance, "must be >= 0");
  if (saturation_points < 1) return bad("saturation_points", saturation_points, "must be >= 1");
  if (!positive(tactile_variance)) return bad("tactile_variance", tactile_variance, "must be > 0");
  if (!unit(tactile_t)) return bad("tactile_t", tactile_t, "must be in [0, 1]");
  if (!(std::isfinite(tactile_pressure_threshold_kpa) && tactile_pressure_threshold_kpa >= 0.0))
    return bad("tactile_pressure_threshold_kpa", tactile_pressure_threshold_kpa, "must be >= 0");
  if (!positive(robot_mass_kg)) return bad("robot_mass_kg", robot_mass_kg, "must be > 0");
  for (const auto& m : tactile_modules) {
    if (m.id.empty()) return Status::invalid("RobotParams: a tactile module has no 'id'");
    if (m.rows <= 0 || m.cols <= 0)
      return Status::invalid("RobotParams: tactile module '" + m.id + "' has no rows/cols");
  }
  return Status::ok();
}

std::string RobotParams::print() const {
  std::ostringstream o;
  o << "name: " << name << "\nresolution_m: " << resolution_m << "\nmax_range_m: " << max_range_m
    << "\nfootprint_radius_m: " << footprint_radius_m
    << "\nclearance_height_m: " << clearance_height_m << "\nstep_critical_m: " << step_critical_m
    << "\nslope_critical_rad: " << slope_critical_rad
    << "\nroughness_critical_m: " << roughness_critical_m << "\nweight_step: " << weight_step
    << "\nweight_slope: " << weight_slope << "\nweight_roughness: " << weight_roughness
    << "\nt_threshold: " << t_threshold << "\nsigma2_threshold: " << sigma2_threshold
    << "\nm_free: " << m_free << "\nm_occ: " << m_occ << "\nneighbour_band_m: " << neighbour_band_m
    << "\nsupport_radius_max_m: " << support_radius_max_m
    << "\nmin_support_voxels: " << min_support_voxels << "\nprior_variance: " << prior_variance
    << "\nmeasurement_variance: " << measurement_variance
    << "\ncoverage_variance: " << coverage_variance << "\nsaturation_points: " << saturation_points
    << "\ntactile_variance: " << tactile_variance << "\ntactile_t: " << tactile_t
    << "\ntactile_modules: " << tactile_modules.size() << "\n";
  return o.str();
}

}  // namespace octotrav
