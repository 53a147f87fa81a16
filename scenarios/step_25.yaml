# A single step of 0.25 m (above the 0.20 m step limit) across the floor; the robot drives
# towards it and stops 1.2 m before it, after 5.3 m of approach (long enough for the rings to
# sweep the scored band). Resolution 0.1 m to keep the ctest run short.
description: 25 cm step, approached and not climbed
kind: blocked
resolution_m: 0.1
max_range_m: 15.0
sensor: {range_noise_m: 0.03, seed: 225}
path:
  - {x: -3.0, y: 0.0, z: 0.0, speed: 1.0}
  - {x: 2.3, y: 0.0, z: 0.0}
solids:
  - slab: {x: [-8.0, 14.0], y: [-8.0, 8.0], top: 0.0, thickness: 0.2}
  - box: {min: [3.5, -8.0, 0.0], max: [14.0, 8.0, 0.25], surface: floor}
