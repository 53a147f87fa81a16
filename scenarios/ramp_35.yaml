# A 35 deg ramp (above the 30 deg slope limit) up to a platform 1.4 m high. The robot drives
# towards its foot and stops 1.2 m before it, after 5.3 m of approach (long enough for the rings
# to sweep the scored band). Scored: the floor and the ramp face (ground below 1.3 m); the
# platform top is out of the sensor's sight from the floor and is not scored. Resolution 0.1 m
# to keep the ctest run short.
description: 35 deg ramp, approached and not climbed
kind: blocked
resolution_m: 0.1
max_range_m: 15.0
sensor: {range_noise_m: 0.03, seed: 135}
levels:
  - {name: floor_and_ramp, z_max: 1.3, height: 0.0}
path:
  - {x: -3.0, y: 0.0, z: 0.0, speed: 1.0}
  - {x: 2.3, y: 0.0, z: 0.0}
solids:
  - slab: {x: [-8.0, 14.0], y: [-8.0, 8.0], top: 0.0, thickness: 0.2}
  - ramp: {foot: [3.5, 0.0, 0.0], length: 1.9994, width: 3.0, angle_deg: 35, yaw_deg: 0}
  - box: {min: [5.4994, -1.5, 0.0], max: [8.4994, 1.5, 1.4], surface: floor}
