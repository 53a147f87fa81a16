# A ledge: the robot drives on a platform 1.0 m high towards its edge and stops 1.5 m before the
# drop. Scored within 3 m of the path (all levels): the platform, and the floor below as far as
# it is in reach of the score band; the floor right under the edge is hidden by the edge itself.
# Resolution 0.1 m to keep the ctest run short.
description: ledge with a 1 m drop, approached from above
kind: blocked
resolution_m: 0.1
max_range_m: 15.0
score_radius_m: 3.0
sensor: {range_noise_m: 0.03, seed: 61}
path:
  - {x: -2.0, y: 0.0, z: 1.0, speed: 1.0}
  - {x: 2.5, y: 0.0, z: 1.0}
solids:
  - slab: {x: [-8.0, 14.0], y: [-8.0, 8.0], top: 0.0, thickness: 0.2}
  - box: {min: [-8.0, -6.0, 0.0], max: [4.0, 6.0, 1.0], surface: floor}
