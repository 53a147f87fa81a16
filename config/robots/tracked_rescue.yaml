# OctoTrav robot description: a tracked rescue robot with four flippers (45 kg class,
# body 0.70 m x 0.50 m, Velodyne VLP-16). Schema, units and the origin of every number:
# docs/robot.md. Relative paths are taken relative to this file's folder.
name: tracked_rescue

urdf:
  file: tracked_rescue.urdf
  base_link: base_link
  lidar_link: velodyne
  flipper_joints: {fl: fl_joint, fr: fr_joint, bl: bl_joint, br: br_joint}

map:
  resolution_m: 0.05
  max_range_m: 30.0
  sensor_model:                # OctoMap's occupancy model
    prob_hit: 0.7
    prob_miss: 0.45
    clamp_min: 0.1192
    clamp_max: 0.971

body:
  footprint_radius_m: 0.35
  clearance_height_m: 0.50
  mass_kg: 45.0

traversability:                # equation (1): t = h_w h/h* + s_w s/s* + r_w r/r*
  critical:
    step_height_m: 0.20        # h*
    slope_deg: 30.0            # s*
    roughness_m: 0.05          # r*
  weights:                     # must sum to 1
    step: 0.4
    slope: 0.4
    roughness: 0.2

thresholds:                    # equations (2) and (3)
  t_threshold: 0.5             # t_th
  sigma2_threshold: 0.02       # sigma_th^2
  m_free: 0.3
  m_occ: 0.7

estimator:
  neighbour_band_m: 0.35
  support_radius_max_m: 3.2
  min_support_voxels: 6
  prior_variance: 0.1
  measurement_variance: 0.02
  coverage_variance: 0.2
  saturation_points: 2

tactile:
  calibration: ../calibration/chassis_table1.csv
  pressure_threshold_kpa: 2.0
  variance: 0.01
  touched_t: 0.0
  # Module ids are the MAC addresses of the pads' radio modules. These are made up
  # (locally administered addresses, 02:... prefix): replace them with your robot's.
  modules:
    - {id: "02:0c:7a:00:00:01", name: chassis,   link: chassis_pad,   rows: 15, cols: 15, size_x_m: 0.405, size_y_m: 0.305}
    - {id: "02:0c:7a:00:01:01", name: fl_top,    link: fl_top_pad,    rows: 4,  cols: 4,  size_x_m: 0.15,  size_y_m: 0.05}
    - {id: "02:0c:7a:00:01:02", name: fl_bottom, link: fl_bottom_pad, rows: 4,  cols: 4,  size_x_m: 0.15,  size_y_m: 0.05}
    - {id: "02:0c:7a:00:02:01", name: fr_top,    link: fr_top_pad,    rows: 4,  cols: 4,  size_x_m: 0.15,  size_y_m: 0.05}
    - {id: "02:0c:7a:00:02:02", name: fr_bottom, link: fr_bottom_pad, rows: 4,  cols: 4,  size_x_m: 0.15,  size_y_m: 0.05}
    - {id: "02:0c:7a:00:03:01", name: bl_top,    link: bl_top_pad,    rows: 4,  cols: 4,  size_x_m: 0.15,  size_y_m: 0.05}
    - {id: "02:0c:7a:00:03:02", name: bl_bottom, link: bl_bottom_pad, rows: 4,  cols: 4,  size_x_m: 0.15,  size_y_m: 0.05}
    - {id: "02:0c:7a:00:04:01", name: br_top,    link: br_top_pad,    rows: 4,  cols: 4,  size_x_m: 0.15,  size_y_m: 0.05}
    - {id: "02:0c:7a:00:04:02", name: br_bottom, link: br_bottom_pad, rows: 4,  cols: 4,  size_x_m: 0.15,  size_y_m: 0.05}
