# Overhangs: a table whose top (0.35 .. 0.40 m) is lower than the robot's 0.50 m clearance, so
# the floor under it is not traversable, and a beam whose underside (0.70 m) is higher, so the
# robot drives under it. The robot passes beside the table and under the beam. Scored: the floor
# (the tops of the table and the beam are not ground the robot can reach and are mostly out of
# sight). Resolution 0.1 m to keep the ctest run short.
description: table lower than the robot beside the path, beam higher than it across the path
kind: blocked
resolution_m: 0.1
max_range_m: 15.0
sensor: {range_noise_m: 0.03, seed: 51}
levels:
  - {name: floor, z_max: 0.3, height: 0.0}
path:
  - {x: 0.0, y: 0.0, z: 0.0, speed: 1.0}
  - {x: 7.0, y: 0.0, z: 0.0}
solids:
  - slab: {x: [-8.0, 15.0], y: [-8.0, 8.0], top: 0.0, thickness: 0.2}
  # table, 1.2 x 0.8 m, 1.3 m to the side of the path
  - slab: {x: [2.5, 3.7], y: [1.0, 1.8], top: 0.40, thickness: 0.05, surface: other}
  - cylinder: {centre: [2.55, 1.05], radius: 0.03, z: [0.0, 0.35]}
  - cylinder: {centre: [3.65, 1.05], radius: 0.03, z: [0.0, 0.35]}
  - cylinder: {centre: [2.55, 1.75], radius: 0.03, z: [0.0, 0.35]}
  - cylinder: {centre: [3.65, 1.75], radius: 0.03, z: [0.0, 0.35]}
  # beam across the path at x = 5, on two posts
  - box: {min: [4.9, -2.0, 0.70], max: [5.1, 2.0, 0.85]}
  - box: {min: [4.9, -2.2, 0.0], max: [5.1, -2.0, 0.85]}
  - box: {min: [4.9, 2.0, 0.0], max: [5.1, 2.2, 0.85]}
