#pragma once

#include <string>
#include <vector>

#include "octree_trav/Status.h"

namespace octotrav {

/// One tactile module of the robot (a pad with its radio), as the robot config lists it.
struct TactileModuleParams {
  std::string id;         ///< MAC address of the module's radio, e.g. "a4:cf:12:00:00:01"
  std::string name;       ///< "chassis", "fl_top", "fl_bottom", ... (pad name)
  std::string link;       ///< URDF link the pad's frame is attached to
  int rows = 0;           ///< contact points along the pad's x axis
  int cols = 0;           ///< contact points along the pad's y axis
  double size_x_m = 0.0;  ///< active area along x [m]
  double size_y_m = 0.0;  ///< active area along y [m]
};

/// Everything the core needs to know about the robot: footprint, clearance, the critical values
/// and weights of equation (1), the thresholds of equations (2) and (3), the map and estimator
/// settings. A plain struct: the YAML/URDF loader (octotrav::robot) fills it, tests set it.
struct RobotParams {
  std::string name = "tracked_rescue";

  // --- map --------------------------------------------------------------------------------
  double resolution_m = 0.05;  ///< leaf voxel edge [m]
  double max_range_m = 30.0;   ///< endpoints farther than this from the sensor are not inserted
  double prob_hit = 0.7;       ///< occupancy sensor model (OctoMap's defaults)
  double prob_miss = 0.45;     ///< not OctoMap's 0.4: thin obstacles survive (docs/robot.md)
  double clamp_min = 0.1192;
  double clamp_max = 0.971;

  // --- body -------------------------------------------------------------------------------
  double footprint_radius_m = 0.35;  ///< horizontal radius of the footprint and of clearance
  double clearance_height_m = 0.50;  ///< lowest obstacle height above ground that blocks the body

  // --- equation (1) -----------------------------------------------------------------------
  double step_critical_m = 0.20;       ///< h*: climbable step height
  double slope_critical_rad = 0.5236;  ///< s*: 30 degrees
  double roughness_critical_m = 0.05;  ///< r*: RMS residual of the local plane
  double weight_step = 0.4;            ///< h_w
  double weight_slope = 0.4;           ///< s_w
  double weight_roughness = 0.2;       ///< r_w

  // --- equations (2) and (3) --------------------------------------------------------------
  double t_threshold = 0.5;        ///< t_th: t below it (and known) is traversable
  double sigma2_threshold = 0.02;  ///< sigma_th^2: at or above it a voxel is unknown
  double m_free = 0.3;             ///< occupancy probability at or below it: free
  double m_occ = 0.7;              ///< at or above it: occupied

  // --- estimator (see docs/traversability.md) ---------------------------------------------
  double neighbour_band_m = 0.35;      ///< |dz| of a neighbour surface voxel to count
  double support_radius_max_m = 3.2;   ///< the support may grow to this to span LiDAR rings
  int min_support_voxels = 6;          ///< fewer voxels than this cannot fit a plane
  double prior_variance = 0.1;         ///< sigma2 with no support
  double measurement_variance = 0.02;  ///< per 0.1 m x 0.1 m of fully seen support
  double coverage_variance = 0.2;      ///< added per unobserved footprint sector (of 8)
  int saturation_points = 2;           ///< endpoints at which a voxel counts fully

  // --- tactile ----------------------------------------------------------------------------
  std::string urdf_path;         ///< absolute after loading
  std::string calibration_path;  ///< absolute after loading
  std::vector<TactileModuleParams> tactile_modules;
  double tactile_pressure_threshold_kpa = 2.0;  ///< contacts below it are ignored
  double tactile_variance = 0.01;               ///< variance of one touch observation of t
  double tactile_t = 0.0;                       ///< t observed by a touch (driven over)
  double robot_mass_kg = 45.0;

  /// Checks ranges and consistency; the message names the first offending key.
  Status validate() const;
  /// A human-readable dump, one "key: value" a line.
  std::string print() const;
};

}  // namespace octotrav
