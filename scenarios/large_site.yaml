# A large site: 50 x 50 m of rolling ground (a seeded heightfield with 2 m of height change, 0.5
# m grid) with containers and pillars on it. The robot drives a 160 m loop at 1.5 m/s; ctest
# runs the first 300 scans only (test_scans). Resolution 0.1 m and a 20 m max range keep the run
# short. Scored within 4.5 m of the path: the loop runs 5 m inside the site's edge, a drop.
description: 50 x 50 m site with 2 m of height change, containers and pillars
kind: site
resolution_m: 0.1
max_range_m: 20.0
test_scans: 300
score_radius_m: 4.5
sensor: {range_noise_m: 0.03, seed: 91}
path:
  - {x: 5.0, y: 5.0, speed: 1.5}
  - {x: 45.0, y: 5.0}
  - {x: 45.0, y: 45.0}
  - {x: 5.0, y: 45.0}
  - {x: 5.0, y: 5.0}
solids:
  - heightfield: {min: [0.0, 0.0], max: [50.0, 50.0], spacing: 0.5, base_z: 0.0, relief: 2.0,
                  waves: 5, wavelength_min: 25.0, wavelength_max: 60.0, seed: 3}
  - box: {centre: [15.0, 10.0, 1.5], size: [6.0, 2.4, 5.0], yaw_deg: 0}
  - box: {centre: [30.0, 12.0, 1.5], size: [6.0, 2.4, 5.0], yaw_deg: 30}
  - box: {centre: [40.0, 25.0, 1.5], size: [2.4, 6.0, 5.0], yaw_deg: 0}
  - box: {centre: [25.0, 40.0, 1.5], size: [12.0, 2.4, 5.0], yaw_deg: -10}
  - cylinder: {centre: [10.0, 30.0], radius: 0.4, z: [-1.0, 4.0]}
  - cylinder: {centre: [20.0, 25.0], radius: 0.4, z: [-1.0, 4.0]}
  - cylinder: {centre: [35.0, 35.0], radius: 0.4, z: [-1.0, 4.0]}
