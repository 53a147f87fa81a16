# A seeded rubble field (6 x 6 m, 80 pieces: yawed blocks half sunk into the floor and a few
# upright pipes, 0.1 .. 0.6 m across and up to 0.4 m high) beside a clear lane that the robot
# drives along. Resolution 0.1 m to keep the ctest run short.
description: rubble field of 80 seeded pieces beside the path
kind: rough
resolution_m: 0.1
max_range_m: 15.0
sensor: {range_noise_m: 0.03, seed: 81}
path:
  - {x: 0.0, y: -4.5, z: 0.0, speed: 1.0}
  - {x: 10.0, y: -4.5, z: 0.0}
solids:
  - slab: {x: [-8.0, 18.0], y: [-12.0, 8.0], top: 0.0, thickness: 0.2}
  - rubble: {min: [2.0, -3.0], max: [8.0, 3.0], z: 0.0, count: 80, seed: 7,
             size_min: [0.1, 0.1, 0.05], size_max: [0.6, 0.6, 0.4]}
