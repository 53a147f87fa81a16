# A stair flight of 8 steps (0.15 m rise, 0.30 m run, 1.2 m wide: 27 deg on average) up to a
# landing 1.2 m high. By equation (1) the flight itself is not traversable for this robot
# (slope, step and roughness add up over t_th); the floor around it is. The robot drives towards
# the foot and stops 1.2 m before it, after 5.3 m of approach (long enough for the rings to
# sweep the scored band). Scored: the floor and the flight below the landing (the landing is out
# of sight from the floor). Resolution 0.1 m to keep the ctest run short.
description: stair flight of 8 steps, approached
kind: rough
resolution_m: 0.1
max_range_m: 15.0
sensor: {range_noise_m: 0.03, seed: 31}
levels:
  - {name: floor_and_flight, z_max: 1.15, height: 0.0}
path:
  - {x: -3.0, y: 0.0, z: 0.0, speed: 1.0}
  - {x: 2.3, y: 0.0, z: 0.0}
solids:
  - slab: {x: [-8.0, 14.0], y: [-8.0, 8.0], top: 0.0, thickness: 0.2}
  - stairs: {foot: [3.5, 0.0, 0.0], steps: 8, rise: 0.15, run: 0.30, width: 1.2, yaw_deg: 0}
  - box: {min: [5.9, -1.5, 0.0], max: [8.0, 1.5, 1.2]}
